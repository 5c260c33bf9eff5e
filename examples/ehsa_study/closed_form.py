"""CROSS-CHECK ONLY: closed forms of the paper's model, restated in Python from
/work/shared/spec/model-notes.md (Eqs. 1-8, Eq. 9 corrected) and Table 1.

Nothing in the study's results comes from here: these formulas fill the columns labelled
"closed form (cross-check)" beside the FMU's numbers, and the tests.
"""

import cmath
import math

# Table 1, SI.
TABLE_1 = {
    "k_t": 0.170,
    "k_e": 0.170,
    "R_int": 10.2,
    "J_m": 120e-7,
    "J_g": 17.6e-7,
    "J_b": 1248e-7,
    "k_g": 12.0,
    "eta_g": 0.83,
    "lead": 0.060,
    "eta_b": 0.95,
}


def screw(p=TABLE_1):
    """d = lead / (2 pi), m/rad."""
    return p["lead"] / (2.0 * math.pi)


def added_mass(p=TABLE_1):
    """Eq. 7 less m: (J_m k_g^2 eta_g^2 + J_g + J_b) / (d^2 eta_b^2), kg."""
    return (p["J_m"] * p["k_g"] ** 2 * p["eta_g"] ** 2 + p["J_g"] + p["J_b"]) / (
        screw(p) ** 2 * p["eta_b"] ** 2
    )


def m_eq(m, p=TABLE_1):
    return m + added_mass(p)


def c_eq(r_load, p=TABLE_1):
    """Eq. 8, N s/m."""
    return (
        p["k_e"] * p["k_t"] * p["k_g"] ** 2 * p["eta_g"] ** 2 / ((p["R_int"] + r_load) * screw(p) ** 2 * p["eta_b"] ** 2)
    )


def load_power_gain(r_load, p=TABLE_1):
    """P_load / z'^2 from Eqs. 1, 2, 4: (k_e k_g eta_g / (d eta_b))^2 R_load / (R_int + R_load)^2."""
    emf_per_velocity = p["k_e"] * p["k_g"] * p["eta_g"] / (screw(p) * p["eta_b"])
    return emf_per_velocity**2 * r_load / (p["R_int"] + r_load) ** 2


def omega_n(k, m, p=TABLE_1):
    return math.sqrt(k / m_eq(m, p))


def steady_power(k, m, f, r_load, amplitude=0.01, p=TABLE_1):
    """Steady mean load power 0.5 g (w Z)^2, Z = m w^2 A / |k - m_eq w^2 + i c_eq w|, W."""
    w = 2.0 * math.pi * f
    z = m * w * w * amplitude / math.hypot(k - m_eq(m, p) * w * w, c_eq(r_load, p) * w)
    return 0.5 * load_power_gain(r_load, p) * (w * z) ** 2


def steady_body_acceleration_rms(k, m, f, r_load, amplitude=0.01, p=TABLE_1):
    """RMS of the absolute body acceleration in steady state, m/s^2.

    Stroke phasor Z = m w^2 A / (k - m_eq w^2 + i c w) (base y = A e^{iwt});
    body x = y + z, so |x''| = w^2 |A + Z|.
    """
    w = 2.0 * math.pi * f
    zc = m * w * w * amplitude / complex(k - m_eq(m, p) * w * w, c_eq(r_load, p) * w)
    return w * w * abs(amplitude + zc) / math.sqrt(2.0)


def mean_power_from_rest(k, m, f, r_load, window=20.0, amplitude=0.01, p=TABLE_1):
    """Mean load power over [0, window] from rest, W, integrated analytically.

    z(t) = steady sinusoid + homogeneous response cancelling it at t = 0. Writing the stroke
    velocity as v(t) = sum_i a_i e^{mu_i t} (mu = +-i w, lambda_1, lambda_2),
    integral_0^T v^2 = sum_ij a_i a_j (e^{(mu_i + mu_j) T} - 1) / (mu_i + mu_j).
    """
    w = 2.0 * math.pi * f
    me, c = m_eq(m, p), c_eq(r_load, p)
    force = m * w * w * amplitude
    kk, cc = k - me * w * w, c * w
    den = kk * kk + cc * cc
    zs, zc = force * kk / den, -force * cc / den  # z_p = zs sin + zc cos
    ph = complex(zc, -zs) / 2.0  # z_p = ph e^{iwt} + conj
    root = cmath.sqrt(c * c - 4.0 * me * k)
    l1, l2 = (-c + root) / (2.0 * me), (-c - root) / (2.0 * me)
    # z_h = C1 e^{l1 t} + C2 e^{l2 t}: z(0) = 0, v(0) = 0.
    c1 = (-w * zs + l2 * zc) / (l1 - l2)
    c2 = -zc - c1
    amps = [1j * w * ph, -1j * w * ph.conjugate(), l1 * c1, l2 * c2]
    rates = [1j * w, -1j * w, l1, l2]
    total = 0.0
    for ai, mi in zip(amps, rates):
        for aj, mj in zip(amps, rates):
            s = mi + mj
            if abs(s) * window < 1e-12:
                total += ai * aj * window
            else:
                total += ai * aj * (cmath.exp(s * window) - 1.0) / s
    return load_power_gain(r_load, p) * total.real / window


def optimal_load(k, m, f, p=TABLE_1):
    """R_opt = sqrt(R_int^2 + (G w / |k - m_eq w^2|)^2), G = c_eq (R_int + R_load), Ohm
    (the closed form of physics::optimal_load: dP/dR_load = 0 of steady_power)."""
    w = 2.0 * math.pi * f
    g = c_eq(0.0, p) * p["R_int"]
    x = abs(k - m_eq(m, p) * w * w)
    return math.sqrt(p["R_int"] ** 2 + (g * w / x) ** 2)
