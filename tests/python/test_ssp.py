"""The full car with four harvesters as SSP 1.0 (ehsa_fmu.ssp, python/ehsa_fmu/ssp.py):
target/cosim/FullCarEHSA.ssp valid against the SSP 1.0 schemas that fmpy ships, run by
libcosim's SSP loader, by Ecos's (ecospy) and by the project's fmpy master, and the Jacobi coupling error against
the exact monolithic full car. Short horizons (under a second)."""

import io
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from ehsa_fmu import paths, ssp, vehicle
from lxml import etree

SCHEMAS = Path(fmpy.__file__).parent / "ssp" / "schema"


@pytest.fixture(scope="module")
def archive(tmp_path_factory):
    for identifier in set(ssp.COMPONENTS.values()):
        if not paths.fmu(identifier).is_file():
            pytest.fail(f"{identifier}.fmu is missing: run `cargo fmu` first", pytrace=False)
    return ssp.write()


@pytest.fixture(scope="module")
def files(archive):
    with zipfile.ZipFile(archive) as z:
        return {name: z.read(name) for name in z.namelist()}


def schema(name):
    return etree.XMLSchema(etree.parse(str(SCHEMAS / name)))


def test_the_archive_holds_the_ssd_the_fmus_and_one_ssv_per_case(files):
    identifiers = ("FullCarRide", "BallScrewStrut", "SkyhookController")
    expected = {"SystemStructure.ssd", *(f"resources/{identifier}.fmu" for identifier in identifiers)}
    expected |= {f"resources/{case}.ssv" for case in ssp.CASES}
    expected |= {ssp.variant(case) for case in ssp.CASES if case != ssp.DEFAULT_CASE}
    assert set(files) == expected
    # The FMUs are the packaged ones, byte for byte.
    for identifier in identifiers:
        assert files[f"resources/{identifier}.fmu"] == paths.fmu(identifier).read_bytes()


def test_the_ssd_is_valid_ssp_1_0(files):
    description = schema("SystemStructureDescription.xsd")
    document = etree.fromstring(files["SystemStructure.ssd"])
    assert description.validate(document), description.error_log
    assert document.get("version") == "1.0"


@pytest.mark.parametrize("case", sorted(set(ssp.CASES) - {ssp.DEFAULT_CASE}))
def test_each_variant_is_valid_ssp_1_0_and_the_system_with_its_case_bound_first(files, case):
    description = schema("SystemStructureDescription.xsd")
    document = etree.fromstring(files[ssp.variant(case)])
    assert description.validate(document), description.error_log
    default = etree.fromstring(files["SystemStructure.ssd"])

    def bindings(doc):
        return [
            [b.get("source") for b in c.iterfind(".//{*}ParameterBinding")] for c in doc.iterfind(".//{*}Component")
        ]

    # Every component binds the case's .ssv first, then the others, as in the default.
    for mine, theirs in zip(bindings(document), bindings(default), strict=True):
        assert mine[0] == f"resources/{case}.ssv"
        assert sorted(mine) == sorted(theirs)
    # Else the same system: without the bindings the two documents are equal.
    for doc in (document, default):
        for component in doc.iterfind(".//{*}Component"):
            component.remove(component.find("{*}ParameterBindings"))
    assert etree.tostring(document) == etree.tostring(default)


@pytest.mark.parametrize("case", sorted(ssp.CASES))
def test_every_ssv_is_valid_ssp_1_0(files, case):
    values = schema("SystemStructureParameterValues.xsd")
    document = etree.fromstring(files[f"resources/{case}.ssv"])
    assert values.validate(document), values.error_log
    assert document.get("name") == case


def test_each_parameter_of_a_case_belongs_to_exactly_one_component_kind(files):
    # One .ssv is bound to every component, so a name both kinds had would be set on both.
    kinds = {
        identifier: {v.name for v in fmpy.read_model_description(str(paths.fmu(identifier))).modelVariables}
        for identifier in set(ssp.COMPONENTS.values())
    }
    for case in ssp.CASES:
        for name in ssp.parameters(io.BytesIO(files[f"resources/{case}.ssv"])):
            owners = [k for k, names in kinds.items() if name in names]
            assert len(owners) == 1, (case, name, owners)


def test_every_connection_joins_an_output_to_an_input_of_the_same_unit(archive, tmp_path):
    with zipfile.ZipFile(archive) as z:
        z.extractall(tmp_path)
    components, links = ssp.read(tmp_path)
    # Per corner: 6 car -> strut, 1 strut -> car, 2 car -> controller, 1 controller -> strut.
    assert len(links) == 10 * len(ssp.CORNERS)
    variables = {
        name: {v.name: v for v in fmpy.read_model_description(str(fmu)).modelVariables}
        for name, (fmu, _) in components.items()
    }
    for start, start_conn, end, end_conn in links:
        out, inp = variables[start][start_conn], variables[end][end_conn]
        assert (out.causality, inp.causality) == ("output", "input")
        assert out.unit == inp.unit, (start_conn, end_conn)
    # Every input of every component is driven (the struts' R_load by their controllers).
    for name, vs in variables.items():
        driven = {e for _, _, el, e in links if el == name}
        assert {v.name for v in vs.values() if v.causality == "input"} == driven, name


@pytest.fixture(scope="module")
def libcosim_run(archive):
    return ssp.run_libcosim(1e-3, 0.4)


@pytest.fixture(scope="module")
def fmpy_run(archive):
    return ssp.run_fmpy(1e-3, 0.4)


def test_libcosim_and_the_fmpy_master_agree_to_rounding(libcosim_run, fmpy_run):
    # The same algorithm (fixed-step Jacobi) over the same FMUs: measured 4e-15 of each
    # signal's scale; 1e-12 leaves room for the order of floating-point sums.
    for name, values in fmpy_run.items():
        scale = np.max(np.abs(values))
        assert np.max(np.abs(libcosim_run[name] - values)) <= 1e-12 * scale, name


@pytest.mark.parametrize("case", sorted(ssp.CASES))
def test_libcosim_applies_every_parameter_of_every_case(archive, case):
    # Read back from libcosim after initialization: each component holds the case's value of
    # each parameter it has (the .ssv's text is repr(float) or an int: exact).
    values = ssp.CASES[case]
    wanted = [
        (name, p)
        for name, identifier in ssp.COMPONENTS.items()
        for p in values
        if p in {v.name for v in fmpy.read_model_description(str(paths.fmu(identifier))).modelVariables}
    ]
    assert {p for _, p in wanted} == set(values)
    held = ssp.libcosim_values(case, wanted)
    for (component, p), value in held.items():
        assert value == values[p], (component, p, value)


# The cases that start with every output at 0 (a level road under the wheels at rest); on
# the others (iso_c_50: the road's height at t = 0 is not 0) the start is not at rest.
LEVEL_START = sorted(c for c, values in ssp.CASES.items() if values.get("road") in (0, 1, 2))


@pytest.mark.parametrize("case", sorted(set(ssp.CASES) - {ssp.DEFAULT_CASE}))
def test_libcosim_runs_every_case_as_the_fmpy_master_does(libcosim_run, archive, case):
    # libcosim loads the case's variant; the fmpy master picks the case's set by name from
    # SystemStructure.ssd. The same Jacobi scheme: from a level start equal to rounding,
    # 1e-12 of each scale as above (measured: up to 5.7e-15). Where the outputs at t = 0 are
    # not 0 (the ISO road's height at the start drives the tyres, the accelerations and,
    # through the strut's inertance, F_strut), the two initialise the algebraic loop
    # differently: libcosim iterates the transfer once per FMU (5 times) in Initialization
    # Mode, the fmpy master transfers once in it and once after. That start differs by a
    # step's coupling error, and so do the runs: measured 1.4e-2 of the scale of the car's
    # signals, up to 0.97 of the struts' (their outputs follow the inputs, the first samples
    # differ most); asserted on the car's within 5e-2 (Jacobi's coupling error at 1 ms is
    # 3.7e-2), the struts' not compared.
    libcosim = ssp.run_libcosim(1e-3, 0.4, case=case)
    fmpy = ssp.run_fmpy(1e-3, 0.4, case=case)
    level = case in LEVEL_START
    for name, values in fmpy.items():
        if not level and not name.startswith(f"{ssp.CAR}."):
            continue
        scale = np.max(np.abs(values))
        assert np.max(np.abs(libcosim[name] - values)) <= (1e-12 if level else 5e-2) * scale, name
    # And it is not the default case (which would agree with itself): the strokes differ.
    strokes = [f"{ssp.CAR}.stroke_{c}" for c in ssp.CORNERS]
    assert max(np.max(np.abs(libcosim[n] - libcosim_run[n])) for n in strokes) > 0.1 * max(
        np.max(np.abs(libcosim_run[n])) for n in strokes
    )


def test_libcosim_refuses_a_case_the_archive_lacks(archive):
    with pytest.raises(ValueError, match="no system description binding 'no_such_case'"):
        ssp.run_libcosim(1e-3, 0.01, case="no_such_case")


def test_ecos_runs_the_same_scheme_and_reads_after_the_transfer(fmpy_run):
    # Ecos steps every FMU, moves the outputs to the inputs, then reports: the states agree
    # to rounding (measured 4e-14 of their scale), and the strut's outputs, which follow
    # from its inputs, are the fmpy master's one sample later (measured 1.5e-13).
    ecos = ssp.run_ecos(1e-3, 0.4)
    for name, values in fmpy_run.items():
        scale = np.max(np.abs(values))
        if name in ssp.STATE_SIGNALS or name == "time":
            assert np.max(np.abs(ecos[name] - values)) <= 1e-12 * scale, name
        else:
            assert np.max(np.abs(ecos[name][:-1] - values[1:])) <= 1e-12 * scale, name


def test_libcosim_applies_the_bound_case(libcosim_run, archive):
    # bump_left rolls the car; bump_both (same bump on both tracks) does not: libcosim's
    # roll is that of its default case, and so the .ssv reached it.
    both = ssp.run_fmpy(1e-3, 0.4, case="bump_both")
    assert np.max(np.abs(libcosim_run["car.roll"])) > 1e-3
    assert np.max(np.abs(both["car.roll"])) < 1e-12


def test_ecos_picks_the_case_by_name():
    both = ssp.run_ecos(1e-3, 0.4, case="bump_both")
    assert np.max(np.abs(both["car.heave"])) > 1e-3
    assert np.max(np.abs(both["car.roll"])) < 1e-12


@pytest.fixture(scope="module")
def exact(archive):
    return vehicle.reference(0.8, 1e-4, **ssp.REFERENCE_ARGS[ssp.DEFAULT_CASE])


def jacobi_error(step, exact):
    return ssp.coupling_errors(ssp.run_fmpy(step, 0.8), exact)["stroke"]


def test_the_coupled_car_converges_to_the_monolithic_one_at_first_order(exact):
    # Jacobi holds each link over a step: a first-order coupling error (halving the step
    # halves it; 1.6..2.4 allows for the higher-order terms). Measured: 3.7e-2 of the
    # largest stroke at 1 ms, 7.2e-2 at 2 ms (every link, the accelerations that drive the
    # strut's 16-kg inertance included, is a step late). The monolithic car has the
    # same parameters, so this also checks that the case reached every FMU.
    e2, e1 = jacobi_error(2e-3, exact), jacobi_error(1e-3, exact)
    assert e1 < 0.05, e1
    assert 1.6 < e2 / e1 < 2.4, (e2, e1)


def test_the_extrapolating_master_is_second_order(exact):
    # The loop closed exactly at each point and the inputs moved linearly by their rates:
    # halving the step quarters the error (3..5 allows for higher-order terms). Measured
    # 7.4e-3 at 4 ms, 1.8e-3 at 2 ms, 4.5e-4 at 1 ms (Jacobi: 3.7e-2 at 1 ms).
    def error(step):
        return ssp.coupling_errors(ssp.run_fmpy(step, 0.8, scheme="extrapolating"), exact)["stroke"]

    e4, e2 = error(4e-3), error(2e-3)
    assert e2 < 5e-3, e2
    assert 3.0 < e4 / e2 < 5.0, (e4, e2)


def test_the_error_table_has_a_row_per_master_and_step(archive):
    masters = {name: ssp.MASTERS[name] for name in ("libcosim", "fmpy (extrapolating)")}
    table = ssp.error_table(t_end=0.4, steps=(2e-3, 4e-3), masters=masters).splitlines()
    rows = [line.split("|")[1:-1] for line in table if line.startswith("| ") and "ms" in line]
    assert [(r[0].strip(), r[1].strip()) for r in rows] == [(m, s) for m in masters for s in ("2 ms", "4 ms")]
    # Every error a finite number below 1 (relative to the reference's largest value).
    assert all(0.0 <= float(x) < 1.0 for r in rows for x in r[2:])
