"""The FMI 3.0 FMUs (target/fmu/fmi3/) through fmpy: valid, laid out with the
platform tuple, and their trajectories those of the FMI 2.0 FMUs built from
the same model definitions (the same binary serves both)."""

import zipfile

import fmpy
import numpy as np
import pytest
from ehsa_fmu import paths
from fmpy.validation import validate_fmu

FMU2 = paths.fmu("BallScrewEHSA").parent
FMU3 = FMU2 / "fmi3"
OUTPUTS = {
    "BallScrewEHSA": ["z", "v", "a", "F_base", "P_avg", "E_load"],
    "BallScrewStrut": ["F_strut", "stroke", "v_stroke", "P_load", "E_load"],
    "FullCarRide": ["heave", "pitch", "roll", "y_hub_fl", "a_hub_rr", "v_body_rl", "F_tyre_fr"],
    "QuarterCarRoad": ["y_hub", "v_hub", "a_hub", "F_tyre"],
    "SkyhookController": ["R_load", "c_des", "c_strut"],
    "SpringDamper": ["x", "v", "a"],
}


def test_every_fmu_has_an_fmi3_twin():
    assert {p.stem for p in FMU3.glob("*.fmu")} == {p.stem for p in FMU2.glob("*.fmu")} == set(OUTPUTS)


@pytest.mark.parametrize("name", sorted(OUTPUTS))
def test_fmpy_validates_the_fmi3_fmu(name):
    path = str(FMU3 / f"{name}.fmu")
    assert validate_fmu(path) == []
    md = fmpy.read_model_description(path, validate=True)
    assert md.fmiVersion == "3.0"
    md2 = fmpy.read_model_description(str(FMU2 / f"{name}.fmu"))
    assert md.instantiationToken == md2.guid
    assert (md.modelExchange is not None) == (md2.modelExchange is not None)
    assert f"binaries/x86_64-linux/{name}.so" in zipfile.ZipFile(path).namelist()
    # The same variables, units, descriptions and start values, and time.
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name.pop("time").causality == "independent"
    for v2 in md2.modelVariables:
        v3 = by_name.pop(v2.name)
        assert (v3.valueReference, v3.causality, v3.variability) == (v2.valueReference, v2.causality, v2.variability)
        assert v3.type == {"Real": "Float64", "Integer": "Int32"}[v2.type], v2.name
        assert (v3.unit, v3.description, v3.start) == (v2.unit, v2.description, v2.start), v2.name
    assert not by_name
    assert [d.variable.name for d in md.derivatives] == [d.variable.name for d in md2.derivatives]


@pytest.mark.parametrize("name", sorted(OUTPUTS))
def test_co_simulation_is_bit_identical_to_fmi2(name):
    kwargs = dict(output=OUTPUTS[name], output_interval=1e-2, validate=True)
    r2 = fmpy.simulate_fmu(str(FMU2 / f"{name}.fmu"), **kwargs)
    r3 = fmpy.simulate_fmu(str(FMU3 / f"{name}.fmu"), **kwargs)
    for n in OUTPUTS[name]:
        assert np.array_equal(r3[n], r2[n]), n


@pytest.mark.parametrize("name", ["BallScrewEHSA", "FullCarRide", "QuarterCarRoad"])
def test_model_exchange_with_cvode_matches_fmi2_and_the_exact_answer(name):
    kwargs = dict(output=OUTPUTS[name], output_interval=1e-2, validate=True)
    exact = fmpy.simulate_fmu(str(FMU2 / f"{name}.fmu"), **kwargs)
    me2 = fmpy.simulate_fmu(
        str(FMU2 / f"{name}.fmu"), fmi_type="ModelExchange", relative_tolerance=1e-10, record_events=False, **kwargs
    )
    me3 = fmpy.simulate_fmu(
        str(FMU3 / f"{name}.fmu"), fmi_type="ModelExchange", relative_tolerance=1e-10, record_events=False, **kwargs
    )
    for n in OUTPUTS[name]:
        scale = np.max(np.abs(exact[n]))
        # The issue's bound: within 1e-7 (of the signal's scale) of FMI 2.0's
        # ME run; the same derivatives and the same CVode make it identical.
        assert np.max(np.abs(me3[n] - me2[n])) <= 1e-7 * scale, n
        assert np.max(np.abs(me3[n] - exact[n])) <= 1e-6 * scale, n
