"""The monolithic full car with four harvesters (examples/full_car_reference.rs, exact)
against an independent solution: the equations written here by Newton's laws per body,
integrated by scipy's DOP853. Short horizon (1.5 s over a one-sided bump)."""

import math

import numpy as np
import pytest
from ehsa_fmu import reference as ref
from ehsa_fmu import vehicle
from scipy.integrate import solve_ivp

# The example's defaults (FullCarRide's car, Table 1's harvester on 20 kN/m at 10 Ohm).
M, I_PITCH, I_ROLL, A, B, TRACK = 1200.0, 1800.0, 450.0, 1.2, 1.5, 1.5
M_U, K_T = 40.0, 200_000.0
K, R_LOAD = 20_000.0, 10.0
SPEED, HEIGHT, LENGTH, POSITION = 20.0, 0.05, 2.0, 5.0


def road(t, delay):
    """The bump under the left wheels (height, rate), the rear `delay` later."""
    x = SPEED * (t - delay) - POSITION
    if not 0.0 <= x < LENGTH:
        return 0.0, 0.0
    w = 2 * math.pi / LENGTH
    return 0.5 * HEIGHT * (1 - math.cos(w * x)), 0.5 * HEIGHT * w * SPEED * math.sin(w * x)


def scipy_solution(times):
    p = ref.params(k=K)
    c = ref.c_eq(p, R_LOAD)
    b = ref.added_mass(p)  # the inertance m_eq - m
    delay = (A + B) / SPEED
    # Corner levers (along, across): x_i = z + l_i theta + w_i phi.
    lever = [(A, TRACK / 2), (A, -TRACK / 2), (-B, TRACK / 2), (-B, -TRACK / 2)]
    inertia = [M, I_PITCH, I_ROLL]

    def rhs(t, y):
        q, v = y[:7], y[7:]
        r = [road(t, 0.0), (0.0, 0.0), road(t, delay), (0.0, 0.0)]
        # Unknown accelerations u = (z'', theta'', phi'', y_1'' .. y_4''). Strut force on
        # hub i: F_i = k s_i + c s_i' + b s_i'', s_i = x_i - y_i; the body takes -F_i.
        matrix = np.zeros((7, 7))
        forcing = np.zeros(7)
        for i, (along, w) in enumerate(lever):
            arm = np.array([1.0, along, w])
            s = q[0] + along * q[1] + w * q[2] - q[3 + i]
            sd = v[0] + along * v[1] + w * v[2] - v[3 + i]
            f0 = K * s + c * sd
            ds = np.zeros(7)  # s_i'' = ds . u
            ds[:3] = arm
            ds[3 + i] = -1.0
            # Body rows: inertia u_k = -arm_k F_i  ->  inertia u_k + arm_k b ds.u = -arm_k f0
            for k in range(3):
                matrix[k] += arm[k] * b * ds
                forcing[k] -= arm[k] * f0
            # Hub row: m_u u_h = F_i - k_t (y_i - r_i)  ->  m_u u_h - b ds.u = f0 - k_t (y_i - r_i)
            matrix[3 + i] -= b * ds
            forcing[3 + i] += f0 - K_T * (q[3 + i] - r[i][0])
        for k in range(3):
            matrix[k, k] += inertia[k]
        for i in range(4):
            matrix[3 + i, 3 + i] += M_U
        return np.concatenate([v, np.linalg.solve(matrix, forcing)])

    # Piecewise between the bump's edges (front and rear), where the road's curvature jumps.
    edges = [POSITION / SPEED, (POSITION + LENGTH) / SPEED]
    edges += [e + delay for e in edges]
    breaks = [0.0, *sorted(edges), times[-1]]
    y = np.zeros(14)
    out = []
    for t0, t1 in zip(breaks[:-1], breaks[1:], strict=True):
        last = t1 >= times[-1]
        inside = times[(times >= t0) & ((times < t1) | last)]
        t_eval = inside if last else np.append(inside, t1)
        sol = solve_ivp(rhs, (t0, t1), y, method="DOP853", rtol=1e-12, atol=1e-14, t_eval=t_eval)
        assert sol.success, sol.message
        out.append(sol.y[:, : len(inside)])
        y = sol.y[:, -1]
    return np.concatenate(out, axis=1)


@pytest.fixture(scope="module")
def exact():
    return vehicle.reference(1.5, 1e-3, road="bump", sides="left")


def test_monolithic_full_car_matches_an_independent_scipy_solution(exact):
    times = exact["time"]
    y = scipy_solution(times)
    stroke_fl = y[0] + A * y[1] + TRACK / 2 * y[2] - y[3]
    # DOP853 at rtol 1e-12 (error per step ~1e-12 of the state, over ~1e3 steps) against
    # the exact stepper (rounding): measured at most 2.4e-12 of the signal's scale. 1e-10
    # leaves room for other platforms' libm, while 5 % more load resistance moves the heave
    # by 1e-2, a wrong inertance (16 kg on the strut) by percents, a wrong rear delay by
    # order one.
    for name, theirs in [
        ("heave", y[0]),
        ("pitch", y[1]),
        ("roll", y[2]),
        ("y_hub_fl", y[3]),
        ("y_hub_rl", y[5]),
        ("y_hub_fr", y[4]),
        ("stroke_fl", stroke_fl),
    ]:
        scale = np.max(np.abs(exact[name]))
        assert scale > 0, name
        assert np.max(np.abs(exact[name] - theirs)) <= 1e-10 * scale, name


def test_the_load_power_is_the_harvesters_share_of_the_strut_damping(exact):
    # P_load = c_eq R_load / (R_int + R_load) s'^2 (model notes, Sect. 2), per corner.
    p = ref.params(k=K)
    gain = ref.load_power_gain(p, R_LOAD)
    for corner in vehicle.CORNERS:
        np.testing.assert_allclose(exact[f"P_load_{corner}"], gain * exact[f"v_stroke_{corner}"] ** 2, rtol=1e-12)
