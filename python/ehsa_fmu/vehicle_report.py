"""The full-car report (``bash build/run.sh --vehicle``): target/vehicle/report.md and plots.

    python -m ehsa_fmu.vehicle_report [--time SECONDS] [--step SECONDS]

1. Harvested power per corner and in total on ISO 8608 classes A-D at 50 and 100 km/h, 10 Ohm
   loads: the exact steady state of the monolithic car (frequency domain, the road's 500
   cosines; examples/full_car_reference.rs, power=1) against Zuo and Zhang's per-wheel closed
   form.
2. Heave, pitch and roll after a one-sided bump: the monolithic car (exact) and the SSP
   archive run by the fmpy master (extrapolating scheme) and by Ecos (Jacobi).
3. Comfort against harvest on class C at 50 km/h: ISO 2631-1 Wk-weighted RMS vertical body
   acceleration (heave of the centre of mass) against the harvested (load) power, for fixed
   loads across 10-490 Ohm (monolithic, exact) and for the SkyhookController at several
   c_sky (the SSP archive's ``skyhook_iso_c_50`` case, fmpy master, Jacobi), with
   the closed form's power as a reference line.

Every function here runs on a short horizon too (tests/python/test_vehicle_report.py).
"""

import argparse
import math
import time

import numpy as np

from . import iso2631, paths, rust_examples, ssp, vehicle

OUT = paths.TARGET / "vehicle"
CORNERS = vehicle.CORNERS
CLASSES = "ABCD"
SPEEDS_KMH = (50.0, 100.0)
# Table 1's internal resistance: the load receives R_load / (R_int + R_load) of the damper's power.
R_INT = 10.2
# The tyre of FullCarRide and the examples (Wheel::TYPICAL), the ISO 8608 reference frequency.
K_TYRE = 200_000.0
N0 = 0.1
PASSIVE_LOADS = (10.0, 40.0, 160.0, 490.0)
SKYHOOK_C = (500.0, 1500.0, 4000.0)
# The monolithic record's interval for the comfort statistics: Wk is below 0.14 above 80 Hz,
# and 2 ms resolves 250 Hz.
RIDE_DT = 2e-3
# The trade-off's road: class C (index 2), coherent tracks, 50 km/h, as the archive's cases.
TRADE_CLASS = 2
TRADE_SPEED = 50.0 / 3.6
# The first seconds (from rest) are left out of the statistics.
SKIP = 2.0


def zuo_zhang(road_class, speed, r_load=10.0, k_t=K_TYRE):
    """Zuo and Zhang's mean load power of one wheel (W): pi^2 k_t Gd(n0) n0^2 V of the damper
    (any masses, spring, damping and inertance, no tyre damping, road of waviness 2), times
    the load's share R_load / (R_int + R_load). Gd(n0) = 16e-6 * 4^class m^3 (ISO 8608)."""
    gd_n0 = 16e-6 * 4.0**road_class
    return math.pi**2 * k_t * gd_n0 * N0**2 * speed * r_load / (R_INT + r_load)


def steady_power(road_class, speed, r_load=10.0, **options):
    """The monolithic car's exact steady-state mean load power per corner (W, {corner: P}) on
    the road's realisation, and the closed form of one wheel the example prints beside it."""
    args = [f"class={road_class}", f"speed={speed!r}", f"r_load={r_load!r}", "road=iso", "power=1"]
    args += [f"{k}={v}" for k, v in options.items()]
    out = rust_examples.run("full_car_reference", args, capture_output=True, text=True).stdout.splitlines()
    rows = [line.split(",") for line in out[1:]]
    return {r[0]: float(r[1]) for r in rows}, float(rows[0][2])


def weighted_rms(a, dt):
    """ISO 2631-1 Wk-weighted RMS of the acceleration samples `a` (m/s^2) at interval `dt`:
    the spectrum of the record weighted by |Wk(f)| (iso2631.wk), by Parseval. Wk is 0 at 0 Hz,
    so a mean does not count. Exact for sums of sinusoids with whole periods in the record."""
    a = np.asarray(a, dtype=float)
    n = len(a)
    spectrum = np.fft.rfft(a) * iso2631.wk(np.fft.rfftfreq(n, dt))
    weights = np.full(len(spectrum), 2.0)
    weights[0] = 1.0
    if n % 2 == 0:
        weights[-1] = 1.0
    return float(np.sqrt(np.sum(weights * np.abs(spectrum) ** 2)) / n)


def _window(record, skip):
    t = record["time"]
    return t >= skip - 1e-12


def passive_ride(r_load, t_end, dt=RIDE_DT, road_class=TRADE_CLASS, speed=TRADE_SPEED, skip=SKIP, **options):
    """A fixed load on every corner, monolithic (exact): {"P_load": total mean load power (W),
    "P_corner": {corner: W}, "a_w": Wk RMS of the heave acceleration (m/s^2)} over skip..t_end."""
    run = vehicle.reference(
        t_end, dt, road="iso", **{"class": road_class}, speed=speed, r_load=r_load, tracks="coherent", **options
    )
    w = _window(run, skip)
    corner = {c: float(np.mean(run[f"P_load_{c}"][w])) for c in CORNERS}
    return {
        "P_load": sum(corner.values()),
        "P_corner": corner,
        "a_w": weighted_rms(run["heave_acc"][w], dt),
        "R_mean": float(r_load),
    }


RIDE_SIGNALS = (
    [(ssp.CAR, "heave_acc")]
    + [(ssp.STRUTS[c], "E_load") for c in CORNERS]
    + [(ssp.CONTROLLERS[c], "R_load") for c in CORNERS]
)


def cosim_ride(overrides, t_end, step=1e-3, case="skyhook_iso_c_50", skip=SKIP, scheme="jacobi"):
    """The SSP archive's `case` (with `overrides`, e.g. {"c_sky": 1500}) run by the fmpy master:
    the same statistics as passive_ride from the struts' energies (exact integrals over each
    step), the car's heave acceleration and the controllers' loads (their time mean, R_mean)."""
    run = ssp.run_fmpy(step, t_end, case=case, signals=RIDE_SIGNALS, scheme=scheme, overrides=overrides)
    return ride_statistics(run, step, skip)


def ride_statistics(run, step, skip=SKIP):
    """passive_ride's statistics of a co-simulation record (RIDE_SIGNALS)."""
    t = run["time"]
    w = _window(run, skip)
    first = int(np.argmax(w))
    span = t[-1] - t[first]
    corner = {
        c: float((run[f"{ssp.STRUTS[c]}.E_load"][-1] - run[f"{ssp.STRUTS[c]}.E_load"][first]) / span) for c in CORNERS
    }
    # R_load is held over each step from its sample: the samples before the last are the time mean.
    loads = np.concatenate([run[f"{ssp.CONTROLLERS[c]}.R_load"][first:-1] for c in CORNERS])
    return {
        "P_load": sum(corner.values()),
        "P_corner": corner,
        "a_w": weighted_rms(run[f"{ssp.CAR}.heave_acc"][w], step),
        "R_mean": float(np.mean(loads)),
        # The share of the time at the range's top (the skyhook force not dissipative).
        "at_R_max": float(np.mean(loads == np.max(loads))),
    }


def passive_at_equal_harvest(passive, p_load):
    """a_w of the passive curve (rows sorted by load) interpolated at harvested power p_load
    (linear in log power); None outside the curve."""
    p = np.array([r["P_load"] for r in passive])
    a = np.array([r["a_w"] for r in passive])
    order = np.argsort(p)
    if not p.min() <= p_load <= p.max():
        return None
    return float(np.interp(math.log(p_load), np.log(p[order]), a[order]))


BUMP_SIGNALS = [(ssp.CAR, q) for q in ("heave", "pitch", "roll")]


def bump_response(t_end=2.0, step=1e-3, ecos=True):
    """One-sided bump (the archive's bump_left): {engine: record of heave, pitch, roll}."""
    exact = vehicle.reference(t_end, step, **ssp.REFERENCE_ARGS["bump_left"])
    runs = {"monolithic (exact)": {"time": exact["time"], **{f"{ssp.CAR}.{q}": exact[q] for _, q in BUMP_SIGNALS}}}
    runs[f"fmpy master, extrapolating, {step * 1e3:g} ms"] = ssp.run_fmpy(
        step, t_end, case="bump_left", signals=BUMP_SIGNALS, scheme="extrapolating"
    )
    if ecos:
        runs[f"Ecos, Jacobi, {step * 1e3:g} ms"] = ssp.run_ecos(step, t_end, case="bump_left", signals=BUMP_SIGNALS)
    return runs


def road_power(classes=CLASSES, speeds_kmh=SPEEDS_KMH, r_load=10.0):
    """Rows of per-corner steady load power, total, and four times the closed form."""
    rows = []
    for speed_kmh in speeds_kmh:
        for i, name in enumerate(classes):
            corner, zz = steady_power(CLASSES.index(name), speed_kmh / 3.6, r_load)
            rows.append(
                {"class": name, "speed_kmh": speed_kmh, **corner, "total": sum(corner.values()), "zuo_zhang_4": 4 * zz}
            )
    return rows


def quarter_car(road_class, speed, r_load=10.0):
    """The monolithic quarter car's exact steady damper power over the closed form on the same
    road realisation (what the road's band and its cosines alone make of the closed form),
    {"total": ratio}."""
    args = ["road=iso", f"class={road_class}", f"speed={speed!r}", "m=300", "k=20000", f"r_load={r_load!r}", "power=1"]
    out = rust_examples.run("quarter_car_reference", args, capture_output=True, text=True).stdout.splitlines()
    damper, _load, closed = (float(x) for x in out[1].split(","))
    return {"total": damper / closed, **{c: damper / closed for c in CORNERS}}


def departure(road_class=TRADE_CLASS, speed=TRADE_SPEED, r_load=10.0):
    """The full car's total steady load power over four closed-form wheels, {car: ratio}: the
    closed form's limit (identical tracks, so no roll, and front and rear decoupled by a pitch
    inertia of m_s a b: four independent quarter cars), then one change at a time back to the
    car of the report (coherent tracks), and independent tracks."""
    # Body::TYPICAL (physics/src/full_car.rs): its pitch inertia is 1800 kg m^2, 0.83 m_s a b.
    m_s, a, b = 1200.0, 1.2, 1.5
    identical = {"tracks": "coherent", "decay": 0.0}
    cases = {
        "identical tracks, pitch inertia m_s a b (the closed form's limit)": {**identical, "i_pitch": m_s * a * b},
        "identical tracks": identical,
        "coherent tracks (the report's car)": {"tracks": "coherent"},
        "independent tracks": {"tracks": "independent"},
    }
    out = {
        "quarter car (examples/quarter_car_reference.rs), the same left track": quarter_car(road_class, speed, r_load)
    }
    for name, options in cases.items():
        corner, _ = steady_power(road_class, speed, r_load, **options)
        total = 4 * zuo_zhang(road_class, speed, r_load)
        out[name] = {"total": sum(corner.values()) / total, **{c: 4 * p / total for c, p in corner.items()}}
    return out


def _progress(message, start):
    print(f"   [{time.monotonic() - start:6.1f} s] {message}", flush=True)


def _plot_road_power(rows, path):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(SPEEDS_KMH), figsize=(11, 4.5), sharey=True)
    for ax, speed_kmh in zip(np.atleast_1d(axes), SPEEDS_KMH, strict=True):
        sub = [r for r in rows if r["speed_kmh"] == speed_kmh]
        x = np.arange(len(sub))
        for j, c in enumerate(CORNERS):
            ax.bar(x + (j - 1.5) * 0.16, [r[c] for r in sub], 0.16, label=f"corner {c}")
        ax.plot(x, [r["total"] for r in sub], "ko-", label="total")
        ax.plot(x, [r["zuo_zhang_4"] for r in sub], "r--", marker="x", label="4 x Zuo-Zhang wheel")
        ax.set_yscale("log")
        ax.set_xticks(x, [f"class {r['class']}" for r in sub])
        ax.set_title(f"{speed_kmh:g} km/h")
        ax.grid(alpha=0.3, which="both", axis="y")
    np.atleast_1d(axes)[0].set_ylabel("mean load power (W), 10 Ohm loads")
    np.atleast_1d(axes)[0].legend(fontsize=8)
    fig.suptitle("Harvested power on ISO 8608 roads (monolithic car, exact steady state)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_bump(runs, path):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    scale = {"heave": (1e3, "heave (mm)"), "pitch": (1e3, "pitch (mrad)"), "roll": (1e3, "roll (mrad)")}
    for ax, (q, (factor, label)) in zip(axes, scale.items(), strict=True):
        for (name, run), style in zip(runs.items(), ["k-", "C0--", "C1:"], strict=False):
            lw = 2.5 if style == "k-" else 1.2
            ax.plot(run["time"], factor * run[f"{ssp.CAR}.{q}"], style, lw=lw, alpha=0.5 if lw > 2 else 1, label=name)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("A 5 cm, 2 m bump under the left wheels at 72 km/h, 10 Ohm loads")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_trade_off(passive, skyhook, path):
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    r = np.array([p["R_mean"] for p in passive])
    ax1.plot(r, [p["P_load"] for p in passive], "ko-", label="full car (monolithic, exact)")
    fine = np.geomspace(r.min(), r.max(), 100)
    zz = [4 * zuo_zhang(TRADE_CLASS, TRADE_SPEED, x) for x in fine]
    ax1.plot(fine, zz, "r--", label="4 x Zuo-Zhang wheel")
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("R_load (Ohm)")
    ax1.set_ylabel("harvested (load) power, 4 corners (W)")
    ax1.grid(alpha=0.3, which="both")
    ax1.legend(fontsize=8)
    ax2.plot(
        [p["P_load"] for p in passive], [p["a_w"] for p in passive], "ko-", label="passive 10-490 Ohm (monolithic)"
    )
    for p in passive:
        ax2.annotate(f"{p['R_mean']:g}", (p["P_load"], p["a_w"]), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax2.plot(
        [4 * zuo_zhang(TRADE_CLASS, TRADE_SPEED, p["R_mean"]) for p in passive],
        [p["a_w"] for p in passive],
        "r--",
        label="passive a_w at 4 x Zuo-Zhang power",
    )
    ax2.plot([s["P_load"] for s in skyhook], [s["a_w"] for s in skyhook], "bs-", label="skyhook (fmpy master)")
    for s in skyhook:
        ax2.annotate(
            f"c_sky {s['c_sky']:g}", (s["P_load"], s["a_w"]), fontsize=7, xytext=(3, -10), textcoords="offset points"
        )
    ax2.set_xscale("log")
    ax2.set_xlabel("harvested (load) power, 4 corners (W)")
    ax2.set_ylabel("Wk-weighted RMS heave acceleration (m/s²)")
    ax2.grid(alpha=0.3, which="both")
    ax2.legend(fontsize=8)
    fig.suptitle("Comfort against harvest, ISO 8608 class C, 50 km/h, coherent tracks")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--time", type=float, default=10.0, help="seconds of each ride run (the first 2 s are skipped)")
    parser.add_argument("--step", type=float, default=1e-3, help="the co-simulation's communication step (s)")
    args = parser.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    start = time.monotonic()
    OUT.mkdir(parents=True, exist_ok=True)
    _progress(f"writing the SSP archive {paths.relative(ssp.write())}", start)

    _progress("1/4 harvested power on ISO 8608 A-D at 50 and 100 km/h (monolithic, frequency domain)", start)
    roads = road_power()
    _plot_road_power(roads, OUT / "road_power.png")
    limits = departure()

    _progress("2/4 the one-sided bump (monolithic, fmpy master, Ecos)", start)
    bump = bump_response(step=args.step)
    _plot_bump(bump, OUT / "bump_pitch_roll.png")
    exact = bump["monolithic (exact)"]
    bump_errors = {
        name: {
            q: float(
                np.max(np.abs(run[f"{ssp.CAR}.{q}"] - exact[f"{ssp.CAR}.{q}"]))
                / np.max(np.abs(exact[f"{ssp.CAR}.{q}"]))
            )
            for q in ("heave", "pitch", "roll")
        }
        for name, run in bump.items()
        if run is not exact
    }
    peaks = {q: float(np.max(np.abs(exact[f"{ssp.CAR}.{q}"]))) for q in ("heave", "pitch", "roll")}

    _progress(
        f"3/4 passive loads {PASSIVE_LOADS[0]:g}-{PASSIVE_LOADS[-1]:g} Ohm, {args.time:g} s each (monolithic)", start
    )
    passive = []
    for r in PASSIVE_LOADS:
        passive.append(passive_ride(r, args.time))
        _progress(f"   {r:g} Ohm: {passive[-1]['P_load']:.1f} W, a_w {passive[-1]['a_w']:.3f} m/s^2", start)
    # The co-simulation's own error on the same road: the 10 Ohm passive case through the master.
    _progress("   10 Ohm through the fmpy master (its coupling error on this road)", start)
    check = cosim_ride(ssp.passive(10.0), args.time, args.step, case="iso_c_50")
    skyhook = []
    for c_sky in SKYHOOK_C:
        _progress(f"   skyhook c_sky = {c_sky:g} N s/m (fmpy master), then passive at its mean R", start)
        row = cosim_ride({"c_sky": c_sky}, args.time, args.step)
        row["c_sky"] = c_sky
        row["passive_same_R"] = passive_ride(row["R_mean"], args.time)
        row["a_w_equal_harvest"] = passive_at_equal_harvest(passive, row["P_load"])
        skyhook.append(row)
        _progress(f"   skyhook c_sky = {c_sky:g} N s/m: {row['P_load']:.1f} W, a_w {row['a_w']:.3f} m/s^2", start)
    _plot_trade_off(passive, skyhook, OUT / "comfort_harvest.png")

    _progress("4/4 report", start)
    text = report_text(args, roads, limits, bump_errors, peaks, passive, check, skyhook, time.monotonic() - start)
    (OUT / "report.md").write_text(text)
    print(text)
    _progress(f"wrote {paths.relative(OUT / 'report.md')} and its plots", start)


def report_text(args, roads, limits, bump_errors, peaks, passive, check, skyhook, seconds):
    step_ms = f"{args.step * 1e3:g} ms"
    lines = [
        "# The full car with four BS-EHSA harvesters",
        "",
        "FullCarRide (1200 kg body, pitch 1800 kg m², roll 450 kg m², a = 1.2 m, b = 1.5 m, tracks",
        "1.5 m, 40 kg wheels, k_t = 200 kN/m, no tyre damping) with a BS-EHSA of Table 1 on a 20 kN/m",
        "spring at each corner, the car's own struts removed. Made by `bash build/run.sh --vehicle`",
        f"(`python -m ehsa_fmu.vehicle_report`) in {seconds:.0f} s on this machine.",
        "",
        "Engines: **monolithic** = `examples/full_car_reference.rs` (the 7-DOF car and its four",
        "linear harvesters solved exactly; `power=1` gives the exact steady-state mean of the",
        "road's realisation in the frequency domain); **fmpy master** = the SSP archive",
        "`target/cosim/FullCarEHSA.ssp` run by `ehsa_fmu.ssp.run_fmpy` (FullCarRide + 4",
        "BallScrewStrut + 4 SkyhookController) at a coupling step of "
        f"{step_ms}, Jacobi (libcosim's scheme) on the ISO road and the extrapolating scheme",
        f"(loop closed at each point) on the bump; **Ecos** = the same archive in Ecos (Jacobi, {step_ms}).",
        "The extrapolating scheme is not used on the ISO road: it needs the car's output",
        "derivatives, which FullCarRide computes per variable at ~0.3-3 ms each on a 500-cosine road.",
        "",
        "## 1. Harvested power on ISO 8608 roads (10 Ohm loads, coherent tracks)",
        "",
        "Engine: monolithic, exact steady state (500 cosines, 0.011-2.83 cycles/m, seed 1). The",
        "closed form is Zuo and Zhang's damper power of one wheel, pi² k_t Gd(n0) n0² V, times the",
        f"load's share R_load / (R_int + R_load) = 10/{10 + R_INT:g}.",
        "",
        "![road power](road_power.png)",
        "",
        "| class | km/h | fl (W) | fr (W) | rl (W) | rr (W) | total (W) | 4 x closed form (W) | total / closed form |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in roads:
        lines.append(
            f"| {r['class']} | {r['speed_kmh']:g} | "
            + " | ".join(f"{r[c]:.2f}" for c in CORNERS)
            + f" | {r['total']:.2f} | {r['zuo_zhang_4']:.2f} | {r['total'] / r['zuo_zhang_4']:.3f} |"
        )
    lines += [
        "",
        "### Where the full car departs from the closed form, and why",
        "",
        "The closed form is the power a road of white velocity feeds through a tyre spring into",
        "any linear system: each wheel's input power is k_t E[(r - y) r'] and only the",
        "response to its own, uncorrelated, input is correlated with r'. Summed over four",
        "uncorrelated wheels it is the car's total, however the body couples them. The full car",
        "breaks the 'uncorrelated': the rear wheels see the front wheels' road a wheelbase later",
        "(2.7 m / V), while the body still carries the front's response to it unless front and",
        "rear are decoupled (pitch inertia = m_s a b); and coherent tracks correlate left with",
        "right. The total over four closed-form wheels (class C, 50 km/h, 10 Ohm; monolithic,",
        "exact steady state):",
        "",
        "| car | total | fl | fr | rl | rr |",
        "|---|---|---|---|---|---|",
    ]
    lines += [
        f"| {name} | {r['total']:.4f} | " + " | ".join(f"{r[c]:.3f}" for c in CORNERS) + " |"
        for name, r in limits.items()
    ]
    lines += [
        "",
        "(per corner: its power over one closed-form wheel.) In the limit the car is four",
        "independent quarter cars and harvests the closed form but for the road's band limit and",
        "its finite set of cosines, as the quarter car on the same road does (first row). With",
        "the real pitch inertia the total",
        "stays near the closed form, but the front corners harvest less and the rear more: the",
        "rear tyre meets the road the front has already set the body moving on. Coherent and",
        "independent tracks excite roll, a single body motion that front and rear share, and",
        "the rear's road is the front's a wheelbase later, so the rear wheels' inputs are",
        "correlated with the body's response to the front's and the total falls below the",
        "closed form.",
        "",
        "## 2. Pitch and roll after a one-sided bump",
        "",
        "A 5 cm, 2 m bump under the left wheels at 72 km/h (the archive's case `bump_left`), 10 Ohm",
        f"loads. Peaks (monolithic): heave {peaks['heave'] * 1e3:.1f} mm, pitch {peaks['pitch'] * 1e3:.2f} mrad,",
        f"roll {peaks['roll'] * 1e3:.2f} mrad.",
        "",
        "![bump](bump_pitch_roll.png)",
        "",
        "| engine | heave error | pitch error | roll error |",
        "|---|---|---|---|",
    ]
    for name, e in bump_errors.items():
        lines.append(f"| {name} | {e['heave']:.1e} | {e['pitch']:.1e} | {e['roll']:.1e} |")
    lines += [
        "",
        "Error: max |q - q_monolithic| / max |q_monolithic| over 0-2 s.",
        "",
        "## 3. Comfort against harvest (class C, 50 km/h, coherent tracks)",
        "",
        f"Each ride runs {args.time:g} s from rest; the statistics are over {SKIP:g}-{args.time:g} s, on the",
        "same road realisation for every load. Comfort: the ISO 2631-1 Wk-weighted RMS of the",
        "body's vertical (heave) acceleration at its centre of mass (`iso2631.wk`, applied to the",
        "record's spectrum). Harvest: the mean load power of the four corners.",
        "",
        "![comfort and harvest](comfort_harvest.png)",
        "",
        f"Passive loads (engine: monolithic, exact; record at {RIDE_DT * 1e3:g} ms):",
        "",
        "| R_load (Ohm) | harvested (W) | 4 x closed form (W) | a_w (m/s²) | ISO 2631-1 reaction |",
        "|---|---|---|---|---|",
    ]
    for p in passive:
        zz = 4 * zuo_zhang(TRADE_CLASS, TRADE_SPEED, p["R_mean"])
        lines.append(
            f"| {p['R_mean']:g} | {p['P_load']:.2f} | {zz:.2f} | {p['a_w']:.4f} | {iso2631.comfort_reaction(p['a_w'])} |"
        )
    ref = passive[0]
    lines += [
        "",
        f"The fmpy master's own error on this road (the archive's `iso_c_50`, 10 Ohm, {step_ms}):",
        f"harvest {check['P_load']:.3f} W against {ref['P_load']:.3f} W exact "
        f"({check['P_load'] / ref['P_load'] - 1:+.1e}), a_w {check['a_w']:.4f} against {ref['a_w']:.4f} "
        f"({check['a_w'] / ref['a_w'] - 1:+.1e}).",
        "",
        "SkyhookController on every corner (R_min = 10, R_max = 490 Ohm; engine: fmpy master,",
        f"Jacobi, {step_ms}: the controller sees the car's velocities of the last communication",
        "point and its R_load reaches the strut a step later, held over the step; the coupling",
        "error of this engine on the passive case is given above). Passive at the same mean R: the",
        "monolithic car with every load at the skyhook's time-mean R_load; at equal harvest: the",
        "passive curve interpolated (in log power) at the skyhook's harvest.",
        "",
        "| c_sky (N s/m) | harvested (W) | a_w (m/s²) | mean R_load (Ohm) | passive at mean R: W, a_w | passive a_w at equal harvest |",
        "|---|---|---|---|---|---|",
    ]
    for s in skyhook:
        same = s["passive_same_R"]
        equal = "outside the passive range" if s["a_w_equal_harvest"] is None else f"{s['a_w_equal_harvest']:.4f}"
        lines.append(
            f"| {s['c_sky']:g} | {s['P_load']:.2f} | {s['a_w']:.4f} | {s['R_mean']:.1f} | "
            f"{same['P_load']:.2f}, {same['a_w']:.4f} | {equal} |"
        )
    lines += ["", *skyhook_summary(passive, skyhook), ""]
    return "\n".join(lines)


def skyhook_summary(passive, skyhook):
    """The trade-off's reading, from the numbers."""
    same = [s["a_w"] / s["passive_same_R"]["a_w"] - 1 for s in skyhook]
    equal = [s["a_w"] / s["a_w_equal_harvest"] - 1 for s in skyhook if s["a_w_equal_harvest"] is not None]
    best = min(passive, key=lambda p: p["a_w"])
    at_max = [s["at_R_max"] for s in skyhook]
    lines = [
        f"Against a fixed load at its own mean resistance the skyhook changes a_w by {min(same):+.0%} to",
        f"{max(same):+.0%}: it damps hard where the skyhook force is dissipative, where a fixed",
        "high resistance never damps.",
    ]
    if equal:
        lines += [
            f"Against a fixed load that harvests as much, it changes a_w by {min(equal):+.0%} to {max(equal):+.0%}.",
            "A fixed load of a few tens of Ohm damps the heave resonance well and already passes",
            f"most of the damper's power to the load (the most comfortable here: {best['R_mean']:g} Ohm,",
            f"a_w {best['a_w']:.3f} m/s²); the skyhook, realised by the load alone, sits at R_max",
            f"whenever x_body' z' <= 0 ({min(at_max):.0%}-{max(at_max):.0%} of the time here), so its mean damping is",
            "low, and what it leaves undamped then (likely the wheel hop and the body's return",
            "half-cycles) costs more comfort than its skyhook phases gain. The harvester's damping",
            "range (K / (R_int + R) = 70-1725 N s/m over 10-490 Ohm) bounds what any load law can",
            "do. The Jacobi master's one-step lag of R_load is not separated from this here.",
        ]
    return lines


if __name__ == "__main__":
    main()
