"""Files of the realistic section in target/paper/: realistic_fig3.png, realistic_efficiency.png,
realistic_fig3.csv, realistic_optimum.csv, realistic_efficiency.csv, realistic.md, and the
short section of report.md that links them (``summary``)."""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .. import reference as ref  # noqa: E402
from . import paper  # noqa: E402
from . import realistic as rl  # noqa: E402
from .outputs import COLORS, md_table, panel_title, write_csv  # noqa: E402

FIG3_COLUMNS = (
    "config",
    "panel",
    "k",
    "m",
    "f",
    "R_load",
    "P_harvest",
    "P_charge",
    "z_max",
    "E_in",
    "E_load",
    "E_int",
    "E_stop",
    "E_diode",
    "E_bat",
    "E_stored",
    "E_stored_0",
    "balance",
)
OPTIMUM_COLUMNS = (
    "panel",
    "k",
    "m",
    "f",
    "linear_R_opt",
    "linear_P_opt",
    "linear_z_max",
    "limited_R",
    "limited_P",
    "limited_z_max",
    "bridge_R_opt",
    "bridge_P_opt",
    "bridge_z_max",
    "bridge_E_stop_share",
    "battery_V_opt",
    "battery_P_opt",
    "battery_z_max",
    "linear_nfev",
    "bridge_nfev",
    "battery_nfev",
    "linear_at_bound",
    "bridge_at_bound",
    "battery_at_bound",
)
EFFICIENCY_COLUMNS = (
    "config",
    "A",
    "f",
    "v_peak",
    "z_max",
    "P_in",
    "eta",
    "cf_eta",
    "dE_in",
    "dE_load",
    "dE_int",
    "dE_diode",
    "dE_bat",
    "dE_stored",
    "balance",
)


def _select(rows, **keys):
    return [r for r in rows if all(r.get(k) == v for k, v in keys.items())]


def fig3(folder, rows):
    panel_list = [p for p in paper.PANELS if _select(rows, panel=p[0])]
    ncols = 2 if len(panel_list) > 1 else 1
    nrows = math.ceil(len(panel_list) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(7.2 * ncols, 5.0 * nrows), squeeze=False)
    masses = sorted({r["m"] for r in rows})
    for ax, (panel, _spring, k, f) in zip(axes.flat, panel_list):
        for i, m in enumerate(masses):
            color = COLORS[i % len(COLORS)]
            stops = sorted(_select(rows, panel=panel, m=m, config="stops"), key=lambda r: r["R_load"])
            if stops:
                ax.semilogy([r["R_load"] for r in stops], [r["P_harvest"] for r in stops], "-o", color=color, ms=3)
            for r in _select(rows, panel=panel, m=m, config="linear"):
                ax.plot([r["R_load"]], [r["P_harvest"]], "x", color=color, ms=8)
            for r in _select(rows, panel=panel, m=m, config="battery"):
                if r["P_harvest"] > 0.0:
                    ax.axhline(r["P_harvest"], color=color, ls=":", lw=1.2)
        ax.set_title(panel_title(panel, k, f), fontsize=11)
        ax.set_xlabel("external load resistance R_load (Ω)")
        ax.set_ylabel("20-s mean power (W)")
        ax.set_xlim(0, 500)
        ax.grid(True, which="both", alpha=0.25)
    for ax in list(axes.flat)[len(panel_list) :]:
        ax.set_visible(False)
    handles = [plt.Line2D([], [], color=COLORS[i % len(COLORS)], lw=2) for i in range(len(masses))]
    labels = [f"m = {m:g} kg" for m in masses]
    handles += [
        plt.Line2D([], [], color="k", marker="o", ms=3),
        plt.Line2D([], [], color="k", marker="x", ls="", ms=8),
        plt.Line2D([], [], color="k", ls=":"),
    ]
    labels += ["±50 mm stops, resistor", "linear model (paper), 490 Ω", "stops, 12-V battery via bridge"]
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle(
        "Fig. 3 with ±50 mm end stops (resistor load) and with a 12-V battery behind a 0.7-V diode bridge, A = 10 mm",
        fontsize=12,
    )
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    fig.savefig(os.path.join(folder, "realistic_fig3.png"), dpi=120)
    plt.close(fig)


def efficiency(folder, rows):
    """Left: efficiency against frequency per amplitude (FMU points, closed-form lines);
    right: the same points against the peak stroke velocity A w, with the power in."""
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(13.0, 5.2))
    amplitudes = sorted({r["A"] for r in rows if r["config"] == "battery"})
    v_th = rl.threshold_velocity()
    for i, a in enumerate(amplitudes):
        sel = sorted(_select(rows, A=a, config="battery"), key=lambda r: r["f"])
        color = COLORS[i % len(COLORS)]
        ax.semilogx([r["f"] for r in sel], [r["eta"] for r in sel], "o", color=color, ms=5)
        fine = [sel[0]["f"] * (sel[-1]["f"] / sel[0]["f"]) ** (j / 400.0) for j in range(401)]
        ax.semilogx(
            fine,
            [rl.bench_efficiency(a, f) for f in fine],
            "-",
            color=color,
            lw=1.2,
            label=f"A = {1e3 * a:g} mm (threshold {v_th / (2 * math.pi * a):.2f} Hz)",
        )
        ax2.semilogx(
            [r["v_peak"] for r in sel], [r["eta"] for r in sel], "o", color=color, ms=5, label=f"A = {1e3 * a:g} mm"
        )
    lin = sorted(_select(rows, config="linear"), key=lambda r: r["f"])
    if lin:
        ax.semilogx([r["f"] for r in lin], [r["eta"] for r in lin], "ks--", ms=5, label="paper's model, 490 Ω (any A)")
    bat = [r for r in rows if r["config"] == "battery"]
    if bat:
        v_lo, v_hi = min(r["v_peak"] for r in bat), max(r["v_peak"] for r in bat)
        fine_v = [v_lo * (v_hi / v_lo) ** (j / 400.0) for j in range(401)]
        ax2.semilogx(
            fine_v, [rl.bench_efficiency(v, 1.0 / (2 * math.pi)) for v in fine_v], "k-", lw=1, label="closed form"
        )
        ax2.axvline(v_th, color="0.5", ls=":", label=f"threshold {1e3 * v_th:.1f} mm/s")
        ax3 = ax2.twinx()
        pos = sorted((r for r in bat if r["P_in"] > 0.0 and r["eta"] > 0.0), key=lambda r: r["v_peak"])
        ax3.loglog([r["v_peak"] for r in pos], [r["eta"] * r["P_in"] for r in pos], "v", color="0.35", ms=4)
        ax3.set_ylabel("power into the battery (W), ▼", color="0.35")
    for a_ in (ax, ax2):
        a_.xaxis.set_major_formatter(ScalarFormatter())
        a_.xaxis.set_minor_formatter(NullFormatter())
        a_.set_ylim(0, 1.3)
        a_.grid(True, which="both", alpha=0.25)
        a_.set_ylabel("efficiency: battery energy / mechanical energy in")
    ax.set_xlabel("excitation frequency f (Hz)")
    ax2.set_xlabel("peak stroke velocity A w (m/s)")
    ax.legend(fontsize=8, loc="upper center", ncol=2)
    ax2.legend(fontsize=8, loc="upper right", ncol=2)
    ax.set_title("against frequency: FMU (●), closed form (—)", fontsize=10)
    ax2.set_title("against peak stroke velocity: one curve", fontsize=10)
    fig.suptitle("Bench test (stroke imposed): a 12-V battery behind a 0.7-V diode bridge", fontsize=12)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "realistic_efficiency.png"), dpi=120)
    plt.close(fig)


def _row(rows, **keys):
    sel = _select(rows, **keys)
    return sel[0] if sel else None


def write(folder, *, fig3_rows, optimum_rows, efficiency_rows, reference, timing, runner_description):
    """Writes the CSVs, the figures and realistic.md; returns (the text, the key numbers)."""
    write_csv(os.path.join(folder, "realistic_fig3.csv"), fig3_rows, FIG3_COLUMNS)
    write_csv(os.path.join(folder, "realistic_optimum.csv"), optimum_rows, OPTIMUM_COLUMNS)
    write_csv(os.path.join(folder, "realistic_efficiency.csv"), efficiency_rows, EFFICIENCY_COLUMNS)
    fig3(folder, fig3_rows)
    efficiency(folder, efficiency_rows)
    runs = (
        len(fig3_rows)
        + len(efficiency_rows)
        + sum(r["linear_nfev"] + r["bridge_nfev"] + r["battery_nfev"] for r in optimum_rows)
    )
    key = {}
    out = []
    w = out.append
    w("# Beyond the paper: a realistic harvester (stroke limit, diode bridge, battery)\n")
    w(
        "Part of `bash build/run.sh --paper` (skip it with `--no-realistic`). Every number is an output of "
        "the packaged `BallScrewEHSA.fmu` through fmpy with its opt-in extensions (docs/model-notes.md "
        "Sect. 9); closed forms are cross-checks only. The configuration:\n\n"
        f"- **stroke limit** ±{1e3 * rl.STROKE_MAX:g} mm: `stroke_max = {rl.STROKE_MAX}`, end stops "
        f"`k_stop = {rl.K_STOP:g} N/m` (a stiff elastomer bump stop, 1 kN per mm, 14 times the hard spring) and "
        f"`c_stop = {rl.C_STOP:g} N s/m` (contact damping ratio c_stop / (2 sqrt(k_stop m_eq)) 0.18 at 16 kg to "
        "0.04 at 600 kg);\n"
        f"- **battery**: `load_type = 2`, `V_bat = {rl.V_BAT:g} V`, `V_d = {rl.V_D:g} V` per diode (two conduct), "
        f"`R_bat = {rl.R_BAT:g} Ω` (a 12-V pack's internal resistance; R_int = 10.2 Ω dominates the circuit);\n"
        "- friction and coil inductance stay off, and the efficiencies stay in the kinematics "
        "(`efficiency_model = 0`, the paper's, which this study keeps; the power-flow model, 1, is opt-in).\n"
    )
    w(
        f"Run: {runs} simulations on {runner_description}; "
        + ", ".join(f"{k} {v:.1f} s" for k, v in timing.items())
        + ". Files: `realistic_fig3.png`, `realistic_fig3.csv`, `realistic_optimum.csv`, "
        "`realistic_efficiency.png`, `realistic_efficiency.csv`.\n"
    )

    # --- Fig. 3
    w("## Fig. 3 with the stroke limit and with the battery (20-s means from rest, A = 10 mm)\n")
    body = []
    for panel, _s, k, f in paper.PANELS:
        for m in sorted({r["m"] for r in _select(fig3_rows, panel=panel)}):
            lin = _row(fig3_rows, panel=panel, m=m, config="linear")
            stops = _row(fig3_rows, panel=panel, m=m, config="stops", R_load=lin["R_load"]) if lin else None
            bat = _row(fig3_rows, panel=panel, m=m, config="battery")
            if not (lin and stops and bat):
                continue
            body.append(
                [
                    panel,
                    f"{m:g}",
                    f"{lin['P_harvest']:.4g}",
                    f"{1e3 * lin['z_max']:.4g}",
                    f"{stops['P_harvest']:.4g}",
                    f"{1e3 * stops['z_max']:.4g}",
                    f"{100 * stops['E_stop'] / stops['E_in']:.1f}" if stops["E_in"] else "0",
                    f"{bat['P_harvest']:.4g}",
                    f"{bat['P_charge']:.4g}",
                    f"{1e3 * bat['z_max']:.4g}",
                    f"{100 * bat['E_bat'] / bat['E_in']:.1f}" if bat["E_in"] > 0 else "-",
                ]
            )
    r_max = max(r["R_load"] for r in _select(fig3_rows, config="linear"))
    w(
        md_table(
            [
                "panel",
                "m (kg)",
                f"linear P ({r_max:g} Ω, W)",
                "linear max |z| (mm)",
                f"stops P ({r_max:g} Ω, W)",
                "stops max |z| (mm)",
                "stops: E_stop / E_in (%)",
                "battery E_bat / 20 s (W)",
                "into the battery's EMF (W)",
                "battery max |z| (mm)",
                "E_bat / E_in (%)",
            ],
            body,
        )
    )
    lin_rows = _select(fig3_rows, config="linear")
    quoted = []
    for q_panel, _k, q_m, _f, watts, _text in paper.QUOTED_POWERS:
        lin = _row(fig3_rows, panel=q_panel, m=q_m, config="linear")
        stops = _row(fig3_rows, panel=q_panel, m=q_m, config="stops", R_load=r_max)
        bat = _row(fig3_rows, panel=q_panel, m=q_m, config="battery")
        if lin and stops and bat:
            quoted.append((q_panel, q_m, watts, lin, stops, bat))
            key[f"quoted_{q_panel}"] = (lin["P_harvest"], stops["P_harvest"], bat["P_harvest"], bat["z_max"])
    text = "\nThe paper's quoted cases at 490 Ω: " + "; ".join(
        f"({p}) {m:g} kg: paper {watts:g} W, linear FMU {lin['P_harvest']:.1f} W with a largest stroke of "
        f"{1e3 * lin['z_max']:.0f} mm; with the ±50 mm stops {stops['P_harvest']:.1f} W "
        f"({stops['P_harvest'] / lin['P_harvest']:.2f} of it, largest stroke {1e3 * stops['z_max']:.1f} mm); "
        f"into the 12-V battery {bat['P_harvest']:.1f} W"
        for p, m, watts, lin, stops, bat in quoted
    )
    at_r = [(r, _row(fig3_rows, panel=r["panel"], m=r["m"], config="stops", R_load=r["R_load"])) for r in lin_rows]
    at_r = [(a, b) for a, b in at_r if b]
    inside = [(a, b) for a, b in at_r if a["z_max"] < rl.STROKE_MAX]
    outside = [(a, b) for a, b in at_r if a["z_max"] >= rl.STROKE_MAX]
    same = max((abs(b["P_harvest"] / a["P_harvest"] - 1.0) for a, b in inside), default=math.nan)
    cut = [b["P_harvest"] / a["P_harvest"] for a, b in outside]
    bats = _select(fig3_rows, config="battery")
    silent = [r for r in bats if r["E_bat"] == 0.0]
    c_bat = ref.c_eq(ref.PAPER, rl.R_BAT)
    lin_by = {(r["panel"], r["m"]): r for r in lin_rows}
    res_bat = [
        b for b in bats if lin_by.get((b["panel"], b["m"])) and lin_by[(b["panel"], b["m"])]["z_max"] >= rl.STROKE_MAX
    ]
    gain = [
        b["P_harvest"] / lin_by[(b["panel"], b["m"])]["P_harvest"]
        for b in bats
        if (b["panel"], b["m"]) in lin_by and b["P_harvest"] > lin_by[(b["panel"], b["m"])]["P_harvest"]
    ]
    gained = [(a, b) for a, b in outside if b["P_harvest"] > a["P_harvest"]]
    key["stops_unchanged_inside"] = (len(inside), same)
    w(
        text + ".\n\nWhat changed against the linear model, and why:\n\n"
        "1. **The stroke limit caps the resonant cases.** Of the "
        f"{len(at_r)} cases at {r_max:g} Ω, {len(outside)} have a linear stroke beyond ±50 mm (up to "
        f"{1e3 * max((a['z_max'] for a, _b in outside), default=0.0):.0f} mm: at resonance the only damping is "
        f"the generator's c_eq = {ref.c_eq(ref.PAPER, r_max):.1f} N s/m); with the stops they harvest "
        + (f"{min(cut):.2f} to {max(cut):.2f} times the linear power. " if cut else "nothing different. ")
        + "The stops take part of the energy (`E_stop`: their damping and the spring energy lost when a "
        "contact releases) and detune the oscillator, so the rod's velocity, which the generator "
        "converts, is bounded by the 50-mm stroke. "
        + (
            "Where the excitation is above the linear resonance ("
            + ", ".join(f"({a['panel']}) {a['m']:g} kg" for a, _b in gained)
            + ") the stops stiffen the suspension and move its effective resonance towards the excitation: "
            "more power, not less. "
            if gained
            else ""
        )
        + f"The {len(inside)} cases whose linear stroke stays "
        f"inside ±50 mm are unchanged (largest relative difference {same:.1e}).\n"
        "2. **The battery fixes the voltage, not the resistance.** Behind the bridge the current flows "
        f"only while |V_emf| > V_bat + 2 V_d = {rl.V_BAT + 2 * rl.V_D:g} V, i.e. stroke velocity above "
        f"{1e3 * rl.threshold_velocity():.1f} mm/s (EMF constant k_e k_g eta_g / (d eta_b) = "
        f"{rl.emf_per_velocity():.2f} V s/m from Table 1), and then through R_int + R_bat = "
        f"{paper.R_INT + rl.R_BAT:g} Ω only: above the threshold the battery damps like a ~10-Ω load "
        f"(c_eq at R_load = R_bat is {c_bat:.0f} N s/m, {c_bat / ref.c_eq(ref.PAPER, r_max):.0f} times the "
        f"{r_max:g}-Ω value), below it not at all. So the strokes beyond ±50 mm shrink to "
        + (
            f"{1e3 * min(b['z_max'] for b in res_bat):.0f}-{1e3 * max(b['z_max'] for b in res_bat):.0f} mm "
            if res_bat
            else ""
        )
        + "and their power with them, while the heavy, above-resonance cases (the body nearly still, the "
        "stroke about the base amplitude, its velocity above the threshold) gain from the strong damping: "
        f"{len(gain)} of the {len(bats)} cases charge more than the linear model delivers at {r_max:g} Ω, "
        + (f"up to {max(gain):.2f} times. " if gain else "")
        + f"{len(silent)} never reach the threshold and charge nothing.\n"
    )

    # --- the optimum
    if optimum_rows:
        w("## The optimum load under the stroke limit (20-s means from rest)\n")
        body = []
        for r in optimum_rows:
            body.append(
                [
                    f"({r['panel']}) {paper.spring_name(r['k'])}, {r['m']:g} kg, {r['f']:g} Hz",
                    f"{r['linear_R_opt']:.4g}" + (" (bound)" if r["linear_at_bound"] else ""),
                    f"{r['linear_P_opt']:.4g}",
                    f"{1e3 * r['linear_z_max']:.4g}",
                    f"{r['limited_R']:.4g}",
                    f"{r['limited_P']:.4g}",
                    f"{1e3 * r['limited_z_max']:.4g}",
                    f"{r['bridge_R_opt']:.4g}" + (" (bound)" if r["bridge_at_bound"] else ""),
                    f"{r['bridge_P_opt']:.4g}",
                    f"{1e3 * r['bridge_z_max']:.4g}",
                    f"{100 * r['bridge_E_stop_share']:.1f}",
                    f"{r['battery_V_opt']:.4g}" + (" (bound)" if r["battery_at_bound"] else ""),
                    f"{r['battery_P_opt']:.4g}",
                    f"{1e3 * r['battery_z_max']:.4g}",
                ]
            )
            key[f"optimum_{r['panel']}"] = (
                r["linear_R_opt"],
                r["linear_P_opt"],
                r["limited_R"],
                r["limited_P"],
                r["bridge_R_opt"],
                r["bridge_P_opt"],
                r["battery_V_opt"],
                r["battery_P_opt"],
            )
        w(
            "For each panel's resonant mass, bounded Brent over log10 R_load in "
            f"[{math.log10(rl.R_BOUNDS[0]):g}, {math.log10(rl.R_BOUNDS[1]):g}] (xatol {rl.LOG_XATOL:g}) on the "
            "FMU's 20-s mean power: the linear model (the paper's), the linear model restricted to loads "
            "whose largest stroke stays within ±50 mm (the load where it reaches 50 mm, by brentq, when "
            "the unconstrained optimum exceeds it), and the model with the ±50 mm stops and a 0.7-V "
            "diode bridge into R_load (`load_type = 1`: the harvested power is `E_load`), and with the stops "
            "and the bridge into a battery the battery voltage that charges most (`E_bat`).\n"
        )
        w(
            md_table(
                [
                    "case",
                    "linear R_opt (Ω)",
                    "P (W)",
                    "max |z| (mm)",
                    "linear, |z| ≤ 50 mm: R (Ω)",
                    "P (W)",
                    "max |z| (mm)",
                    "stops + bridge R_opt (Ω)",
                    "P (W)",
                    "max |z| (mm)",
                    "E_stop / E_in (%)",
                    "stops + battery: best V_bat (V)",
                    "P into it (W)",
                    "max |z| (mm)",
                ],
                body,
            )
        )
        bat12 = []
        for r in optimum_rows:
            b12 = _row(fig3_rows, panel=r["panel"], m=r["m"], config="battery")
            if b12:
                bat12.append(
                    f"({r['panel']}) {r['battery_P_opt']:.4g} W at {r['battery_V_opt']:.3g} V against "
                    f"{b12['P_harvest']:.4g} W at 12 V"
                )
        if bat12:
            w(
                "\nInto a battery the 'load' is its voltage: the last columns search V_bat "
                f"(log10 over [{math.log10(rl.V_BOUNDS[0]):g}, {math.log10(rl.V_BOUNDS[1]):g}]), which a DC-DC "
                "converter between bridge and battery would set. A fixed 12-V battery is far below the "
                "best voltage at resonance: " + "; ".join(bat12) + ". The higher voltage damps less "
                "(the bridge conducts only near the velocity peaks) and lets the stroke grow to the limit.\n"
            )
        stops_490 = []
        in_range = [r for r in optimum_rows if paper.LOADS[0] <= r["bridge_R_opt"] <= paper.LOADS[-1]]
        for r in optimum_rows:
            s490 = _row(fig3_rows, panel=r["panel"], m=r["m"], config="stops", R_load=paper.LOADS[-1])
            if s490:
                stops_490.append(
                    f"({r['panel']}) {r['bridge_P_opt']:.4g} W at {r['bridge_R_opt']:.4g} Ω against "
                    f"{s490['P_harvest']:.4g} W at 490 Ω"
                )
        if stops_490:
            w(
                f"\nWith the stops the best load is the stroke-limited one, {len(in_range)} of {len(optimum_rows)} "
                "inside the paper's 10-490 Ω range, and worth choosing: "
                + "; ".join(stops_490)
                + " (the resistor without the bridge, from the Fig. 3 runs).\n"
            )
        w(
            "\nThe linear optimum at resonance is a high load (light electrical damping) with strokes far "
            "beyond any strut; restricting the stroke moves the optimum to the load whose damping keeps "
            "the stroke at 50 mm, and the model with the real stops finds its optimum near that load "
            "too: beyond it, more stroke only goes into the stops. The power is what a 50-mm stroke "
            "allows, not what an unbounded resonance would give.\n"
        )

    # --- efficiency
    bat_rows = _select(efficiency_rows, config="battery")
    if bat_rows:
        w("## Bench-test efficiency: battery energy over mechanical energy in\n")
        w(
            f"The bench: a {rl.BENCH_MASS:g}-kg body (the bench's fixed crosshead) on a {rl.BENCH_SPRING:g}-N/m "
            "spring (a damper bench has none; the FMU wants k > 0), started at rest (`v0 = -A w`), so that "
            "the stroke is the imposed base displacement within ~4e-4; the energies over "
            f"{rl.BENCH_PERIODS} whole periods after one period of run-up; efficiency = E_bat / (E_in - "
            "change of E_stored). The closed form (lines in `realistic_efficiency.png`) is the same "
            "ratio for an exactly sinusoidal stroke: conduction while |cos phi| > D / Vp, "
            "|I| = (Vp |cos phi| - D) / (R_int + R_bat).\n"
        )
        freqs = sorted({r["f"] for r in bat_rows})
        amps = sorted({r["A"] for r in bat_rows})
        body = []
        for f in freqs:
            line = [f"{f:g}"]
            for a in amps:
                r = _row(bat_rows, A=a, f=f)
                line.append(f"{r['eta']:.3f} ({max(r['P_in'], 0.0):.3g} W)" if r else "")
            body.append(line)
        w(md_table(["f (Hz)"] + [f"A = {1e3 * a:g} mm: eta (P_in)" for a in amps], body))
        worst = max(bat_rows, key=lambda r: abs(r["eta"] - r["cf_eta"]))
        best = max(bat_rows, key=lambda r: r["eta"])
        zero = [r for r in bat_rows if r["v_peak"] < rl.threshold_velocity()]
        zero_ok = all(r["dE_bat"] == 0.0 for r in zero)
        above = [r for r in bat_rows if r["v_peak"] > rl.threshold_velocity()]
        above_ok = all(r["dE_bat"] > 0.0 for r in above)
        lin = _select(efficiency_rows, config="linear")
        key["eta_worst_vs_closed_form"] = abs(worst["eta"] - worst["cf_eta"])
        key["eta_best"] = (best["eta"], best["A"], best["f"])
        w(
            f"\nThe FMU against the closed form: largest difference in eta {abs(worst['eta'] - worst['cf_eta']):.1e} "
            f"(A = {1e3 * worst['A']:g} mm, f = {worst['f']:g} Hz), the body's residual motion. The threshold: "
            f"{len(zero)} points with peak stroke velocity A w below {1e3 * rl.threshold_velocity():.1f} mm/s have "
            f"E_bat {'exactly 0' if zero_ok else 'NOT 0'}, the {len(above)} above it "
            f"{'all charge' if above_ok else 'do NOT all charge'}. The best efficiency is {best['eta']:.3f} "
            f"(A = {1e3 * best['A']:g} mm, f = {best['f']:g} Hz, peak velocity {best['v_peak']:.3g} m/s).\n\n"
            "Against the linear model: the paper's model with a resistor loses nothing but R_int, so its "
            "bench efficiency is R_load / (R_int + R_load) = "
            f"{paper.LOADS[-1] / (paper.LOADS[-1] + paper.R_INT):.4f} at 490 Ω at every frequency and "
            "amplitude"
            + (f" (FMU: {min(r['eta'] for r in lin):.4f} to {max(r['eta'] for r in lin):.4f})" if lin else "")
            + " (its eta_b and eta_g only scale the damping, Eqs. 7-8: they dissipate nothing). Into a "
            "battery the efficiency depends only on the peak stroke velocity A w (the table's diagonals "
            "repeat: doubling A and halving f gives the same eta): zero below the threshold, highest just "
            f"above it, where it tends to V_bat / (V_bat + 2 V_d) = {rl.V_BAT / (rl.V_BAT + 2 * rl.V_D):.3f} "
            "(the current is small, so R_int's I^2 R_int vanishes against V_bat |I|, but so does the "
            "power), and falling with speed as the current (V_emf - 13.4 V) / 10.25 Ω grows and R_int "
            "takes most of the power (the battery's share tends to R_bat / (R_int + R_bat) -> 0). High "
            "efficiency and high power do not meet: a fixed 12-V battery matches this generator only near "
            f"{1e3 * rl.threshold_velocity():.0f} mm/s. A real harvester would put a DC-DC converter "
            "(maximum power point tracking) between the bridge and the battery.\n"
        )

    # --- checks
    w("## Checks\n")
    balances = [abs(r["balance"]) for r in fig3_rows] + [abs(r["balance"]) for r in efficiency_rows]
    key["balance_worst"] = max(balances)
    w(
        f"- Energy balance E_in = E_load + E_int + E_friction + E_stop + E_diode + E_bat + E_stored - "
        f"E_stored(0), every run: largest residual {max(balances):.1e} of E_in.\n"
    )
    lin = _select(fig3_rows, config="linear")
    if lin:
        worst = max(
            abs(r["P_harvest"] / ref.mean_power_from_rest(paper.params(r["k"], r["m"], r["f"]), r["R_load"]) - 1.0)
            for r in lin
        )
        key["linear_limit_worst"] = worst
        w(
            f"- Linear limit: with the extensions off the same runs give the paper's model: the 20-s means "
            f"agree with the closed form (the study's cross-check) within {worst:.1e}.\n"
        )
    if reference:
        worst_ref = max(abs(a - b) / max(abs(b), 1e-300) for _t, name, a, b in reference if abs(b) > 1e-6)
        key["reference_worst"] = worst_ref
        _p, k, m, f = rl.REFERENCE_POINT
        w(
            f"- The scipy reference (`python/ehsa_fmu/extended_reference.py`, DOP853 at rtol 1e-12 with "
            f"event functions) on the paper's case c ({m:g} kg, {f:g} Hz, 490 Ω) with the stops and the "
            f"battery, at t = {', '.join(f'{t:g}' for t in sorted({t for t, *_ in reference}))} s: "
            f"z, v and every energy agree within {worst_ref:.1e} relative.\n"
        )
    text = "\n".join(out)
    with open(os.path.join(folder, "realistic.md"), "w") as fh:
        fh.write(text)
    return text, key


def summary(key):
    """The short section of report.md that links realistic.md."""
    lines = ["## Beyond the paper: a realistic harvester\n"]
    lines.append(
        "`realistic.md` (with `realistic_fig3.png`, `realistic_efficiency.png`) runs the Fig. 3 cases with "
        "±50 mm end stops and with a 12-V battery behind a 0.7-V diode bridge, the optimum load under the "
        "stroke limit and a bench-test efficiency curve, all through the FMU's extensions."
    )
    for panel, (p_lin, p_stop, p_bat, _z) in sorted((k[7:], v) for k, v in key.items() if k.startswith("quoted_")):
        lines.append(
            f"- ({panel}) quoted case at 490 Ω: linear {p_lin:.1f} W, with the stops {p_stop:.1f} W, into the "
            f"battery {p_bat:.1f} W."
        )
    for panel, (r_lin, p_lin, r_lim, p_lim, r_br, p_br, v_bat, p_bat) in sorted(
        (k[8:], v) for k, v in key.items() if k.startswith("optimum_")
    ):
        lines.append(
            f"- ({panel}) optimum: linear {p_lin:.4g} W at {r_lin:.4g} Ω (stroke unbounded); with the stroke "
            f"within ±50 mm {p_lim:.4g} W at {r_lim:.4g} Ω; with the stops and a bridge {p_br:.4g} W at "
            f"{r_br:.4g} Ω; into a battery at its best voltage {p_bat:.4g} W at {v_bat:.3g} V."
        )
    if "eta_best" in key:
        eta, a, f = key["eta_best"]
        lines.append(f"- Best bench efficiency into the battery {eta:.3f} (A = {1e3 * a:g} mm, f = {f:g} Hz).")
    return "\n".join(lines) + "\n"
