"""Beyond the paper: the harvester with a stroke limit and a battery behind a diode bridge
(the FMU's opt-in extensions, docs/model-notes.md Sect. 9), driven through the packaged
FMU with fmpy like the rest of the study.

Three parts, each from FMU outputs only:

- ``run_fig3``: the Fig. 3 cases with +-50 mm end stops and a resistor load (over R_load),
  and with the end stops and a 12-V battery behind a 0.7-V diode bridge (one run per mass);
- ``run_optimum``: per panel, the load maximising the 20-s mean power with the end stops and
  a diode bridge into R_load, beside the linear model's unconstrained optimum and its
  optimum under the stroke limit (the largest power whose stroke stays within +-50 mm);
- ``run_efficiency``: a bench-test-style efficiency curve, battery energy over mechanical
  energy in, against frequency and amplitude, with the body held still (a very heavy body,
  started at rest), so that the stroke is the imposed displacement.

The closed forms here (``bench_efficiency``, ``threshold_velocity``) are independent Python
formulas from docs/model-notes.md, used only as labelled cross-checks.
"""

import math

from scipy.optimize import brentq, minimize_scalar

from .. import extended_reference
from .. import reference as ref
from . import paper
from .runs import instance

# The stroke limit of the issue: +-50 mm of free stroke from static equilibrium.
STROKE_MAX = 0.05  # m
# End stops: a stiff elastomer bump stop, 1 kN per mm of compression (14 times the hard
# spring, 93 times the soft one). Its damping gives a contact damping ratio
# c_stop / (2 sqrt(k_stop m_eq)) of 0.18 (m = 16 kg) down to 0.04 (m = 600 kg).
K_STOP = 1.0e6  # N/m
C_STOP = 2000.0  # N s/m
# The battery behind the bridge: 12 V, 0.7 V per silicon diode (two conduct at a time), and
# a 50-mOhm series resistance (a 12-V pack's internal resistance is tens of mOhm; against
# R_int = 10.2 Ohm it hardly matters).
V_D = 0.7  # V
V_BAT = 12.0  # V
R_BAT = 0.05  # Ohm

STOPS = {"stroke_max": STROKE_MAX, "k_stop": K_STOP, "c_stop": C_STOP}
BATTERY = {**STOPS, "load_type": 2, "V_d": V_D, "V_bat": V_BAT, "R_bat": R_BAT}
BRIDGE = {**STOPS, "load_type": 1, "V_d": V_D}
CONFIGS = {"linear": {}, "stops": STOPS, "bridge": BRIDGE, "battery": BATTERY}

# The loads of the stroke-limited Fig. 3 (a subset of the paper's 10-490 Ohm).
LOADS = (10.0, 30.0, 70.0, 150.0, 250.0, 370.0, 490.0)
# Samples of z per period, for the largest stroke: the sampled maximum of a sinusoid is at
# most 1 - cos(pi / 32) = 0.5 % low.
SAMPLES_PER_PERIOD = 32
# The resonant mass of each panel (the paper's quoted cases and panel b's 100 kg).
RESONANT = {"a": 24.0, "b": 100.0, "c": 16.0, "d": 200.0}

# The bench: a 1e6-kg body started at rest (v0 = -A w) on a 1-N/m spring (a damper bench has
# no suspension spring; the FMU wants k > 0) stays within ~4e-4 of still, so the stroke is
# the imposed base displacement (the efficiency then within ~1e-5 of the closed form); the
# efficiency is measured over whole periods after one period of run-up.
BENCH_MASS = 1.0e6  # kg
BENCH_SPRING = 1.0  # N/m
BENCH_AMPLITUDES = (0.005, 0.010, 0.020, 0.040)  # m
BENCH_FREQUENCIES = (0.25, 0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0)  # Hz
BENCH_PERIODS = 4

ENERGIES = ("E_in", "E_load", "E_int", "E_friction", "E_stop", "E_diode", "E_bat", "E_stored")
R_BOUNDS = (1.0, 1.0e5)  # Ohm, as the linear optimum's search
V_BOUNDS = (1.0, 1.0e3)  # V, the battery voltage's search (above ~400 V nothing conducts at A = 10 mm)
LOG_XATOL = 1e-3  # in log10(R): 0.23 % in R; the maximum is flat, P moves ~1e-6 there


def emf_per_velocity(p=ref.PAPER):
    """V_emf per stroke velocity, k_e k_g eta_g / (d eta_b) (Eqs. 2, 4), V s/m."""
    return p["k_e"] * p["k_g"] * p["eta_g"] / (ref.screw(p) * p["eta_b"])


def threshold_velocity(v_bat=V_BAT, v_d=V_D, p=ref.PAPER):
    """The stroke velocity above which the bridge conducts into the battery, m/s."""
    return (v_bat + 2.0 * v_d) / emf_per_velocity(p)


def bench_efficiency(amplitude, f, v_bat=V_BAT, v_d=V_D, r_bat=R_BAT, p=ref.PAPER):
    """Closed form of the bench's efficiency for an exactly sinusoidal stroke, no inductance:
    battery energy over the electrical power the transmission delivers, which is the
    mechanical power in over whole periods (k_t = k_e; the paper's model loses nothing in the
    transmission). With V = Vp cos(phi) the bridge conducts for |cos phi| > D / Vp, so over a
    quarter period [0, phi0], phi0 = arccos(D / Vp): |I| = (Vp cos phi - D) / R."""
    vp = emf_per_velocity(p) * amplitude * 2.0 * math.pi * f
    d = v_bat + 2.0 * v_d
    r = p["R_int"] + r_bat
    if vp <= d:
        return 0.0
    phi0 = math.acos(d / vp)
    s = math.sin(phi0)
    mean_i = (vp * s - d * phi0) / r  # times 2 / pi, which cancels
    mean_i2 = (vp * vp * (phi0 / 2.0 + s * math.cos(phi0) / 2.0) - 2.0 * vp * d * s + d * d * phi0) / (r * r)
    return (v_bat * mean_i + r_bat * mean_i2) / (d * mean_i + r * mean_i2)


# --- one run --------------------------------------------------------------------------


def start(fmu, k, m, f, r_load, ext, amplitude=paper.AMPLITUDE, v0=0.0):
    """A new run from rest on this thread's StudyFmu with the extension values `ext`."""
    fmu.fmu.restart(0.0, k=k, m=m, f=f, A=amplitude, R_load=r_load, v0=v0, **ext)


def run(fmu, k, m, f, r_load, ext, window=paper.WINDOW, amplitude=paper.AMPLITUDE):
    """One run of `window` seconds from rest, sampled SAMPLES_PER_PERIOD times per period:
    the energies at the end, the largest |z| sampled, the mean powers, the balance."""
    start(fmu, k, m, f, r_load, ext, amplitude)
    e0 = fmu.get("E_stored")
    n = math.ceil(window * f * SAMPLES_PER_PERIOD)
    z_max = 0.0
    for j in range(1, n + 1):
        fmu.step_to(min(window, j / (f * SAMPLES_PER_PERIOD)))
        z_max = max(z_max, abs(fmu.get("z")))
    values = dict(zip(ENERGIES, fmu.get(*ENERGIES), strict=True))
    row = {"k": k, "m": m, "f": f, "R_load": r_load, "z_max": z_max, "E_stored_0": e0, **values}
    row.update(derived(row, window, ext))
    return row


def derived(row, window, ext):
    """Arithmetic on the energies: mean powers, the charge into the battery, the balance."""
    harvested = row["E_bat"] if ext.get("load_type", 0) == 2 else row["E_load"]
    # integral I^2 = E_int / R_int, so the battery's EMF takes E_bat - R_bat integral I^2.
    charge = row["E_bat"] - ext.get("R_bat", R_BAT) * row["E_int"] / ref.PAPER["R_int"]
    losses = sum(row[e] for e in ENERGIES[1:-1])
    residual = row["E_in"] - losses - (row["E_stored"] - row["E_stored_0"])
    return {
        "P_harvest": harvested / window,
        "P_charge": charge / window if ext.get("load_type", 0) == 2 else 0.0,
        "balance": residual / _scale(row),
    }


def _scale(row):
    """What a balance residual is relative to: E_in, or the stored energy where hardly any
    work is done (a bench run below the bridge's threshold)."""
    return max(abs(row["E_in"]), abs(row["E_stored"]), abs(row["E_stored_0"]), 1e-300)


# --- Fig. 3 with the stroke limit and the battery ---------------------------------------


def fig3_task(item, blob):
    panel, k, m, f, loads, config = item
    fmu = instance(blob)
    rows = []
    for r in loads:
        row = run(fmu, k, m, f, r, CONFIGS[config])
        row.update(panel=panel, config=config)
        rows.append(row)
    return rows


def run_fig3(runner, panel_list, masses=paper.MASSES, loads=None):
    """Rows for every panel and mass: the stroke-limited resistor over `loads`, the battery
    once (R_load plays no part), and the linear model at the largest load for the battery's
    comparison and the stroke it would need. `loads`: LOADS by default."""
    loads = LOADS if loads is None else loads
    items = [(p, k, m, f, tuple(loads), "stops") for (p, _n, k, f) in panel_list for m in masses]
    items += [(p, k, m, f, (max(loads),), "battery") for (p, _n, k, f) in panel_list for m in masses]
    items += [(p, k, m, f, (max(loads),), "linear") for (p, _n, k, f) in panel_list for m in masses]
    chunks = runner.map(fig3_task, items, "realistic Fig. 3 (stops, battery)", weight=1, unit="task")
    return [row for chunk in chunks for row in chunk]


# --- the optimum load under the stroke limit ------------------------------------------


def optimum_task(item, blob):
    """For one case: the linear model's optimum of the 20-s mean over R_load, the largest 20-s
    mean of the linear model whose stroke stays within STROKE_MAX, the optimum over R_load
    with the end stops and a diode bridge into R_load, and with the end stops and the bridge
    into a battery the battery voltage that charges most (what a DC-DC converter between
    bridge and battery would present; R_load plays no part there)."""
    panel, k, m, f, r_bounds, v_bounds, xatol = item
    fmu = instance(blob)
    out = {"panel": panel, "k": k, "m": m, "f": f}
    searches = (
        ("linear", "R", r_bounds, lambda x: (x, CONFIGS["linear"])),
        ("bridge", "R", r_bounds, lambda x: (x, CONFIGS["bridge"])),
        ("battery", "V", v_bounds, lambda x: (paper.LOADS[-1], {**BATTERY, "V_bat": x})),
    )
    for name, var, (b_lo, b_hi), setting in searches:
        lo, hi = math.log10(b_lo), math.log10(b_hi)
        cache = {}

        def evaluate(u, setting=setting, cache=cache):
            if u not in cache:
                r_load, ext = setting(10.0**u)
                cache[u] = run(fmu, k, m, f, r_load, ext)
            return cache[u]

        res = minimize_scalar(
            lambda u, evaluate=evaluate: -evaluate(u)["P_harvest"],
            bounds=(lo, hi),
            method="bounded",
            options={"xatol": xatol},
        )
        best = evaluate(res.x)
        out[f"{name}_{var}_opt"] = float(10.0**res.x)
        out[f"{name}_P_opt"] = best["P_harvest"]
        out[f"{name}_z_max"] = best["z_max"]
        out[f"{name}_E_stop_share"] = best["E_stop"] / best["E_in"] if best["E_in"] else 0.0
        out[f"{name}_nfev"] = res.nfev
        out[f"{name}_at_bound"] = bool(min(abs(res.x - lo), abs(res.x - hi)) < 1e-2)
        if name == "linear":
            out.update(_stroke_limited_linear(evaluate, res.x, best, lo, hi))
    return out


def _stroke_limited_linear(evaluate, u_opt, best, lo, hi):
    """The linear model's largest 20-s mean with z_max <= STROKE_MAX. The stroke grows with
    R_load at and near resonance (less damping); the constrained optimum is the unconstrained
    one when that stays inside, else the load where z_max = STROKE_MAX (brentq on log10 R)
    on the side of the unconstrained optimum that lowers the stroke."""
    if best["z_max"] <= STROKE_MAX:
        return {"limited_R": float(10.0**u_opt), "limited_P": best["P_harvest"], "limited_z_max": best["z_max"]}
    # Find an end of the range whose stroke is inside; low R damps most.
    for end in (lo, hi):
        if evaluate(end)["z_max"] <= STROKE_MAX:
            u = brentq(lambda x: evaluate(x)["z_max"] - STROKE_MAX, min(end, u_opt), max(end, u_opt), xtol=1e-6)
            row = evaluate(u)
            return {"limited_R": float(10.0**u), "limited_P": row["P_harvest"], "limited_z_max": row["z_max"]}
    return {"limited_R": math.nan, "limited_P": math.nan, "limited_z_max": math.nan}


def run_optimum(runner, panel_list, r_bounds=R_BOUNDS, v_bounds=V_BOUNDS, xatol=LOG_XATOL):
    items = [(p, k, RESONANT[p], f, r_bounds, v_bounds, xatol) for (p, _n, k, f) in panel_list]
    return runner.map(optimum_task, items, "realistic optimum (Brent)", unit="search")


# --- the bench-test efficiency curve ------------------------------------------------------


def bench(fmu, amplitude, f, ext=BATTERY, periods=BENCH_PERIODS):
    """The bench: the body held still, the stroke the imposed -A sin(w t). Energies over
    `periods` whole periods after one period of run-up; the efficiency is the battery's
    (or the resistor's) energy over the mechanical energy in, E_in less the change of
    E_stored (which over whole periods is ~0)."""
    w = 2.0 * math.pi * f
    start(fmu, BENCH_SPRING, BENCH_MASS, f, paper.LOADS[-1], ext, amplitude, v0=-amplitude * w)
    z_max = 0.0
    marks = []
    for j in range(1, (periods + 1) * SAMPLES_PER_PERIOD + 1):
        fmu.step_to(j / (f * SAMPLES_PER_PERIOD))
        z_max = max(z_max, abs(fmu.get("z")))
        if j % SAMPLES_PER_PERIOD == 0 and j // SAMPLES_PER_PERIOD in (1, periods + 1):
            marks.append(dict(zip(ENERGIES, fmu.get(*ENERGIES), strict=True)))
    d = {e: marks[1][e] - marks[0][e] for e in ENERGIES}
    mech = d["E_in"] - d["E_stored"]
    out_e = d["E_bat"] if ext.get("load_type", 0) == 2 else d["E_load"]
    row = {"A": amplitude, "f": f, "v_peak": amplitude * w, "z_max": z_max, **{f"d{e}": d[e] for e in ENERGIES}}
    row["P_in"] = mech * f / periods
    row["eta"] = out_e / mech if mech > 0.0 else 0.0
    scale = max(abs(d["E_in"]), abs(marks[1]["E_stored"]), 1e-300)
    row["balance"] = (mech - sum(d[e] for e in ENERGIES[1:-1])) / scale
    return row


def efficiency_task(item, blob):
    amplitude, frequencies, config = item
    fmu = instance(blob)
    rows = []
    for f in frequencies:
        row = bench(fmu, amplitude, f, CONFIGS[config])
        row["config"] = config
        row["cf_eta"] = bench_efficiency(amplitude, f) if config == "battery" else math.nan
        rows.append(row)
    return rows


def run_efficiency(runner, amplitudes=None, frequencies=None):
    """The bench over amplitudes x frequencies (BENCH_AMPLITUDES, BENCH_FREQUENCIES by default)."""
    amplitudes = BENCH_AMPLITUDES if amplitudes is None else amplitudes
    frequencies = BENCH_FREQUENCIES if frequencies is None else frequencies
    items = [(a, tuple(frequencies), "battery") for a in amplitudes]
    # The paper's model on the same bench (resistor 490 Ohm): R_load / (R_int + R_load) at any f, A.
    items.append((paper.AMPLITUDE, tuple(frequencies[::2]), "linear"))
    chunks = runner.map(efficiency_task, items, "bench efficiency", unit="amplitude")
    return [row for chunk in chunks for row in chunk]


# --- the scipy reference on one point -----------------------------------------------------

REFERENCE_POINT = ("c", paper.K_SOFT, 16.0, 2.92)  # the paper's 19-W case, stops and battery
REFERENCE_TIMES = (0.5, 1.0, 2.0)


def reference_check(blob, times=None, ext=BATTERY):
    """The FMU against python/ehsa_fmu/extended_reference.py (scipy DOP853 at rtol 1e-12 with
    event functions) at `times` (REFERENCE_TIMES by default) on REFERENCE_POINT:
    [(t, name, FMU, reference)]."""
    times = REFERENCE_TIMES if times is None else times
    _panel, k, m, f = REFERENCE_POINT
    fmu = instance(blob)
    full = {**extended_reference.OFF, **ext}
    model = extended_reference.Model(full, ref.params(k=k, m=m, f=f), r_load=paper.LOADS[-1])
    expected = model.run(times)
    start(fmu, k, m, f, paper.LOADS[-1], ext)
    out = []
    for t, row in zip(times, expected, strict=True):
        fmu.step_to(t)
        for name, value in zip(extended_reference.COLUMNS, row, strict=True):
            out.append((t, name, fmu.get(name), value))
    return out
