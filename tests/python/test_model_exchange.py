"""Model Exchange through fmpy: both FMUs validate with <ModelExchange> beside
<CoSimulation>, CVode at rtol 1e-10 lands on the exact Co-Simulation answer
(with the extensions on too, through their event indicators), the Euler
solver converges at first order, and QuarterCarRoad's bump edges are time
events."""

import fmpy
import numpy as np
import pytest
from ehsa_fmu import paths
from ehsa_fmu.fmu import make_callbacks, unique_name
from fmpy.fmi2 import FMU2Model
from fmpy.validation import validate_fmu
from test_paper_figures import FIG3, FIG3_IDS

EHSA = str(paths.fmu("BallScrewEHSA"))
WHEEL = str(paths.fmu("QuarterCarRoad"))


@pytest.mark.parametrize("fmu", [EHSA, WHEEL], ids=["BallScrewEHSA", "QuarterCarRoad"])
def test_both_interfaces_in_one_valid_description(fmu):
    assert validate_fmu(fmu) == []
    md = fmpy.read_model_description(fmu, validate=True)
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    states = [d.variable.derivative.name for d in md.derivatives]
    assert md.numberOfContinuousStates == len(states) > 0
    if fmu == EHSA:
        # The extensions' exit guards, a regime's at most 8.
        assert md.numberOfEventIndicators == 8
        losses = ["E_friction", "E_stop", "E_diode", "E_bat"]
        assert states == ["z", "v", "E_load", "E_int", "I_coil", *losses]
        assert [d.variable.name for d in md.derivatives] == [
            "v",
            "a",
            "P_load",
            "P_int",
            "dI_coil",
            "P_friction",
            "P_stop",
            "P_diode",
            "P_bat",
        ]
        # der(z) = v depends on v only; der(v) = a on the states and the
        # inputs that drive it (the coil's current with an inductance).
        deps = {d.variable.name: sorted(v.name for v in d.dependencies) for d in md.derivatives}
        assert deps["v"] == ["v"]
        assert deps["a"] == ["I_coil", "R_load", "a_base", "v", "z"]
        assert deps["P_load"] == ["I_coil", "R_load", "v"]
    else:
        assert md.numberOfEventIndicators == 0


def _final(result, name):
    return float(result[name][-1])


@pytest.mark.parametrize("case", FIG3, ids=FIG3_IDS)
def test_cvode_lands_on_the_exact_co_simulation_answer(case):
    _, start, p_avg, _, _ = case
    out = ["P_avg", "E_load", "z", "v"]
    exact = fmpy.simulate_fmu(EHSA, start_values=start, stop_time=20.0, output_interval=0.01, output=out)
    me = fmpy.simulate_fmu(
        EHSA,
        fmi_type="ModelExchange",
        solver="CVode",
        # CVode's error norm is a root mean square over the 9 states; the
        # extensions' 5 stay 0 here and dilute it by sqrt(4 / 9): 6.7e-11 is
        # the 1e-10 that the 4 moving states had alone.
        relative_tolerance=6.7e-11,
        validate=True,
        start_values=start,
        stop_time=20.0,
        output_interval=0.01,
        output=out,
    )
    assert me["time"][-1] == pytest.approx(20.0)
    assert abs(_final(exact, "P_avg") - p_avg) < 0.05
    # The bound: 1e-7 relative on the 20-s mean power and energy.
    for name in ("P_avg", "E_load"):
        got, want = _final(me, name), _final(exact, name)
        assert abs(got - want) <= 1e-7 * abs(want), f"{name}: CVode {got}, exact {want}"
    # And the whole stroke trajectory, against its amplitude (CVode's
    # absolute tolerance is rtol times the 1e-2 m nominal).
    scale = np.max(np.abs(exact["z"]))
    assert np.max(np.abs(me["z"] - exact["z"])) <= 1e-6 * scale


# The realistic harvester: friction with sticking, +-1.5 mm stops, the 12-V
# battery behind the bridge; then also a coil and the power-flow model.
REALISTIC = dict(F_c=300.0, F_s=400.0, c_v=50.0, stroke_max=0.0015, k_stop=1e6, c_stop=500.0, load_type=2)
COIL = dict(REALISTIC, L_coil=0.01, efficiency_model=1)


EHSA3 = str(paths.fmu("BallScrewEHSA").parent / "fmi3" / "BallScrewEHSA.fmu")


@pytest.mark.parametrize(
    "fmu, start",
    [(EHSA, REALISTIC), (EHSA, COIL), (EHSA3, COIL)],
    ids=["realistic", "coil_power_flow", "coil_power_flow_fmi3"],
)
def test_cvode_through_the_regime_switches_lands_on_co_simulation(fmu, start):
    """fmpy's CVode locates each exit by its event indicator, and at the
    event the FMU switches regime (setting a stuck rod's velocity to 0):
    the energies and the stroke land on Co-Simulation's exact answer, and
    the run passes through the same regimes (FMI 2.0, and FMI 3.0's
    fmi3UpdateDiscreteStates)."""
    out = ["z", "E_int", "E_friction", "E_stop", "E_diode", "E_bat", "E_in", "mode"]
    cs = fmpy.simulate_fmu(fmu, start_values=start, stop_time=2.0, output_interval=1e-3, output=out)
    me = fmpy.simulate_fmu(
        fmu,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        validate=True,
        start_values=start,
        stop_time=2.0,
        output_interval=1e-3,
        output=out,
    )
    assert me["time"][-1] == pytest.approx(2.0)
    assert set(me["mode"]) == set(cs["mode"]) and len(set(cs["mode"])) > 5
    # CVode's error at rtol 1e-10 over some 300 events, each located to its
    # root tolerance: measured 2e-9 to 9e-8 relative; a switch missed or a
    # wrong rate is of order 1.
    for name in out[1:-1]:
        got, want = _final(me, name), _final(cs, name)
        assert abs(got - want) <= 1e-6 * max(abs(want), 1e-3), f"{name}: CVode {got}, exact {want}"
    assert _final(cs, "E_friction") > 1.0 and _final(cs, "E_bat") > 0.1
    assert abs(_final(me, "z") - _final(cs, "z")) <= 1e-6 * np.max(np.abs(cs["z"]))


def test_euler_converges_at_first_order():
    """Forward Euler through fmi2GetDerivatives: halving the step halves the
    error against the exact answer (order 1), at steps small enough for the
    asymptotic regime (w h <= 0.004 for the 42.8 rad/s mode). fmpy's Euler
    takes one step per output interval, so the interval is the step."""
    out = ["z", "E_load"]
    grid = 1e-2
    exact = fmpy.simulate_fmu(EHSA, stop_time=1.0, output_interval=grid, output=out)
    errors = []
    for h in (1e-4, 5e-5, 2.5e-5):
        me = fmpy.simulate_fmu(
            EHSA,
            fmi_type="ModelExchange",
            solver="Euler",
            step_size=h,
            validate=True,
            stop_time=1.0,
            output_interval=h,
            output=out,
        )
        every = round(grid / h)
        assert me["time"][::every] == pytest.approx(exact["time"], abs=1e-9)
        errors.append(np.max(np.abs(me["z"][::every] - exact["z"])))
    ratios = [errors[i] / errors[i + 1] for i in range(2)]
    # Order 1: a ratio of 2; the next term of the expansion moves it by O(w h).
    for r in ratios:
        assert 1.9 < r < 2.1, (errors, ratios)


def test_quarter_car_bump_edges_are_time_events(tmp_path):
    """fmi2NewDiscreteStates names the bump's two edges in turn, then none;
    CVode through them lands on the exact Co-Simulation hub motion."""
    md = fmpy.read_model_description(WHEEL)
    unzipdir = fmpy.extract(WHEEL, unzipdir=str(tmp_path))
    fmu = FMU2Model(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.modelExchange.modelIdentifier,
        instanceName=unique_name("wheel"),
    )
    fmu.instantiate(callbacks=make_callbacks())
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        speed = 96.0 / 3.6
        edges = [5.0 / speed, 7.0 / speed]  # bump_position and its end, bump_length 2 m
        seen = []
        while True:
            *_, defined, next_time = fmu.newDiscreteStates()
            if not defined:
                break
            seen.append(next_time)
            fmu.enterContinuousTimeMode()
            fmu.setTime(next_time)
            fmu.enterEventMode()
        assert seen == pytest.approx(edges, rel=1e-15)
    finally:
        fmu.terminate()
        fmu.freeInstance()
    out = ["y_hub", "v_hub"]
    exact = fmpy.simulate_fmu(WHEEL, stop_time=0.6, output_interval=1e-3, output=out)
    me = fmpy.simulate_fmu(
        WHEEL, fmi_type="ModelExchange", relative_tolerance=1e-10, stop_time=0.6, output_interval=1e-3, output=out
    )
    # fmpy stops on each edge and records the instant twice (before and
    # after the event): the 601 regular samples and two per edge.
    assert len(me) == len(exact) + 2 * len(edges)
    for edge in edges:
        assert np.sum(np.isclose(me["time"], edge, rtol=0, atol=1e-12)) == 2, edge
    regular = ~np.isin(np.arange(len(me)), [i for i in range(len(me)) if np.any(np.isclose(me["time"][i], edges))])
    me = me[regular]
    scale = np.max(np.abs(exact["y_hub"]))
    assert scale > 1e-3, "the bump moves the hub"
    assert np.max(np.abs(me["y_hub"] - exact["y_hub"])) <= 1e-6 * scale
