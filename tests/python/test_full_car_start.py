"""FullCarRide.fmu started from a given state (its start-value parameters heave_0 ...
v_hub_rr_0) through fmpy, Co-Simulation and Model Exchange: the free decay on a level road
against the equations written here by Newton's laws per body, integrated by scipy's DOP853.
Short horizon (2 s)."""

import fmpy
import numpy as np
import pytest
from conftest import require
from ehsa_fmu import paths
from scipy.integrate import solve_ivp

CORNERS = ["fl", "fr", "rl", "rr"]
COORDINATES = ["heave", "pitch", "roll"] + [f"y_hub_{c}" for c in CORNERS]
STATES = COORDINATES + ["heave_rate", "pitch_rate", "roll_rate"] + [f"v_hub_{c}" for c in CORNERS]
T_END = 2.0


@pytest.fixture(scope="module")
def car_fmu():
    return require(paths.fmu("FullCarRide"))


@pytest.fixture(scope="module")
def start(car_fmu):
    """The FMU's parameters (their start values)."""
    md = fmpy.read_model_description(car_fmu)
    return {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"}


def scipy_decay(p, y0, times):
    """Free motion from `y0` ([q, q'] in the FMU's state order), no road, no strut force."""
    m_u = [p["m_u_front"]] * 2 + [p["m_u_rear"]] * 2
    k_s = [p["k_s_front"]] * 2 + [p["k_s_rear"]] * 2
    c_s = [p["c_s_front"]] * 2 + [p["c_s_rear"]] * 2
    a, b = p["a"], p["b"]
    lever = [
        (a, p["track_front"] / 2),
        (a, -p["track_front"] / 2),
        (-b, p["track_rear"] / 2),
        (-b, -p["track_rear"] / 2),
    ]
    inertia = [p["m_s"], p["I_pitch"], p["I_roll"]]

    def rhs(t, y):
        q, v = y[:7], y[7:]
        acc = np.zeros(7)
        for i, (along, w) in enumerate(lever):
            arm = np.array([1.0, along, w])
            # The strut's force on the hub, up; the body corner takes its reaction.
            s = q[0] + along * q[1] + w * q[2] - q[3 + i]
            sd = v[0] + along * v[1] + w * v[2] - v[3 + i]
            force = k_s[i] * s + c_s[i] * sd
            acc[:3] -= arm * force
            acc[3 + i] += force - p["k_t"] * q[3 + i] - p["c_t"] * v[3 + i]
        acc[:3] /= inertia
        acc[3:] /= m_u
        return np.concatenate([v, acc])

    sol = solve_ivp(rhs, (0.0, times[-1]), y0, method="DOP853", rtol=1e-12, atol=1e-15, t_eval=times)
    assert sol.success, sol.message
    return sol.y


def fmu_decay(car_fmu, y0, fmi_type, **options):
    start_values = {"road": 0, **{f"{n}_0": x for n, x in zip(STATES, y0, strict=True)}}
    return fmpy.simulate_fmu(
        car_fmu,
        fmi_type=fmi_type,
        stop_time=T_END,
        output_interval=1e-2,
        start_values=start_values,
        output=STATES,
        **options,
    )


# A pitch of 1 degree, nose up, at rest; and every state moved (distinct values), so that a
# start value on the wrong state would show.
CASES = {
    "pitch": np.array([0.0, np.radians(1.0)] + [0.0] * 12),
    "every state": np.array(
        [0.01, -0.005, 0.004, 0.002, -0.003, 0.001, -0.002, 0.05, 0.02, -0.03, 0.3, -0.2, 0.1, -0.4]
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_co_simulation_decays_from_its_start_values_as_the_independent_equations(car_fmu, start, case):
    y0 = CASES[case]
    result = fmu_decay(car_fmu, y0, "CoSimulation", step_size=1e-2)
    expected = scipy_decay(start, y0, result["time"])
    # The FMU is exact (matrix exponential); DOP853 at rtol 1e-12 is good to ~1e-11 of each
    # state's scale over 2 s (measured: up to 2e-12). 1e-9 leaves room for both.
    # A pure pitch leaves the roll and the left-right differences at 0 (symmetric car): those
    # against the largest scale of their kind.
    for k, name in enumerate(STATES):
        scale = np.max(np.abs(expected[k])) or np.max(np.abs(expected[7 * (k // 7) : 7 * (k // 7) + 7]))
        assert np.max(np.abs(result[name] - expected[k])) <= 1e-9 * scale, name
    # A free decay: it starts at the start values and dies out (damping ratio ~0.3).
    assert np.allclose([result[n][0] for n in STATES], y0, rtol=0, atol=1e-15)
    assert abs(result["pitch"][-1]) < 1e-2 * np.max(np.abs(result["pitch"]))


def test_model_exchange_starts_from_the_start_values(car_fmu, start):
    y0 = CASES["every state"]
    result = fmu_decay(car_fmu, y0, "ModelExchange", solver="CVode", relative_tolerance=1e-10)
    expected = scipy_decay(start, y0, result["time"])
    # CVode at rtol 1e-10 on a linear ODE: measured up to 1.5e-8 of each state's scale;
    # 1e-6 is its tolerance, far below a wrong start (an error of order 1).
    for k, name in enumerate(STATES):
        scale = np.max(np.abs(expected[k]))
        assert np.max(np.abs(result[name] - expected[k])) <= 1e-6 * scale, name
