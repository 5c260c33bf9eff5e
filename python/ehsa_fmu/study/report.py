"""report.md: the paper's printed figures beside the FMU's, why they differ, and verdicts
on the paper's claims computed from the results (`verdicts`)."""

import math
import os
from collections import defaultdict

from .. import iso2631, reference
from . import paper
from .outputs import md_table, panel_title, rel, table2_explanation, table2_summary

ETA_G = reference.PAPER["eta_g"]


def _pct(x):
    return f"{100.0 * x:+.2f} %"


def _max_rel(rows, a, b):
    worst = max(rows, key=lambda r: abs(rel(r[a], r[b])))
    return abs(rel(worst[a], worst[b])), worst


def _best_by_mass(rows, panel, key):
    """{m: the row of the largest `key` over the loads of that mass} in one panel."""
    best = {}
    for r in rows:
        if r["panel"] == panel and (r["m"] not in best or r[key] > best[r["m"]][key]):
            best[r["m"]] = r
    return best


def verdicts(rows):
    """The paper's statements about Fig. 3, each judged on `rows` (the grid's results):
    [(panel, statement, verdict, evidence)], verdict "confirmed", "not so" or "not run"
    (the rows lack what the statement is about). Only the numbers decide: change one and
    the verdict follows."""
    out = []
    r_max = max(r["R_load"] for r in rows)

    def largest(panel):
        """(mass with the largest 20-s mean in the panel, its best row) or None."""
        best = _best_by_mass(rows, panel, "P_mean_20s")
        if not best:
            return None
        m = max(best, key=lambda x: best[x]["P_mean_20s"])
        return m, best[m]

    def quoted(panel, m):
        row = next((r for r in rows if r["panel"] == panel and r["m"] == m and r["R_load"] == 490.0), None)
        watts = next(q[4] for q in paper.QUOTED_POWERS if q[0] == panel)
        return row, watts

    # (a) the 24-kg mass dominates, its power rising to the end of the range.
    top = largest("a")
    statement = "the 24-kg mass gives the most power, rising to the end of the 10-490 Ω range"
    if top is None or 24.0 not in {r["m"] for r in rows if r["panel"] == "a"}:
        out.append(("a", statement, "not run", "no 24-kg runs in panel a"))
    else:
        m, row = top
        series = sorted((r for r in rows if r["panel"] == "a" and r["m"] == 24.0), key=lambda r: r["R_load"])
        rising = all(b["P_mean_20s"] > a["P_mean_20s"] for a, b in zip(series, series[1:], strict=False))
        ok = m == 24.0 and rising
        out.append(
            (
                "a",
                statement,
                "confirmed" if ok else "not so",
                f"largest 20-s mean: {m:g} kg, {row['P_mean_20s']:.4g} W at {row['R_load']:g} Ω; the 24-kg "
                f"curve {'rises' if rising else 'does not rise'} monotonically to {r_max:g} Ω",
            )
        )
    # (b) 'Maximum power output is highest for the 100 kg mass'.
    top = largest("b")
    statement = "maximum power output is highest for the 100-kg mass"
    if top is None or 100.0 not in {r["m"] for r in rows if r["panel"] == "b"}:
        out.append(("b", statement, "not run", "no 100-kg runs in panel b"))
    else:
        m, row = top
        out.append(
            (
                "b",
                statement,
                "confirmed" if m == 100.0 else "not so",
                f"largest 20-s mean: {m:g} kg, {row['P_mean_20s']:.4g} W at {row['R_load']:g} Ω",
            )
        )
    # (c) the 16-kg mass gives the most, ~19 W at 490 Ω.
    top = largest("c")
    statement = "the 16-kg mass gives the most, about 19 W at 490 Ω"
    row16, watts = quoted("c", 16.0)
    if top is None or row16 is None:
        out.append(("c", statement, "not run", "no 16-kg run at 490 Ω in panel c"))
    else:
        m, row = top
        close = abs(rel(row16["P_mean_20s"], watts)) <= paper.REL_QUOTED
        out.append(
            (
                "c",
                statement,
                "confirmed" if m == 16.0 and close else "not so",
                f"largest 20-s mean: {m:g} kg ({row['P_mean_20s']:.4g} W at {row['R_load']:g} Ω); 16 kg at "
                f"490 Ω: {row16['P_mean_20s']:.1f} W, {rel(row16['P_mean_20s'], watts):+.1%} from {watts:g} W "
                f"(the reproduction's tolerance is {paper.REL_QUOTED:.1%})",
            )
        )
    # (d) 'heavier masses are overdamped', and the 200-kg mass peaks at the largest R_load, ~37 W.
    sel = [r for r in rows if r["panel"] == "d"]
    statement = "heavier masses are overdamped"
    if not sel:
        out.append(("d", statement, "not run", "no runs in panel d"))
        out.append(("d", "the 200-kg mass peaks at the largest R_load, about 37 W", "not run", "no runs in panel d"))
    else:
        over = sorted({r["m"] for r in sel if r["zeta"] > 1.0})
        under = sorted({r["m"] for r in sel} - set(over))
        # The statement holds if some masses are overdamped and every one of them is
        # heavier than every mass that is not.
        ok = bool(over) and (not under or min(over) > max(under))
        out.append(
            (
                "d",
                statement,
                "confirmed" if ok else "not so",
                "overdamped (zeta = c_eq / (2 sqrt(k m_eq)) > 1) somewhere in the range: "
                + (", ".join(f"{m:g}" for m in over) + " kg" if over else "none")
                + "; never: "
                + (", ".join(f"{m:g}" for m in under) + " kg" if under else "none"),
            )
        )
        statement = "the 200-kg mass peaks at the largest R_load, about 37 W"
        best = _best_by_mass(rows, "d", "P_mean_20s").get(200.0)
        row200, watts = quoted("d", 200.0)
        if best is None or row200 is None:
            out.append(("d", statement, "not run", "no 200-kg run at 490 Ω in panel d"))
        else:
            close = abs(rel(row200["P_mean_20s"], watts)) <= paper.REL_QUOTED
            ok = best["R_load"] == r_max and close
            out.append(
                (
                    "d",
                    statement,
                    "confirmed" if ok else "not so",
                    f"the 200-kg 20-s mean peaks at {best['R_load']:g} Ω ({best['P_mean_20s']:.3g} W; "
                    f"{rel(row200['P_mean_20s'], watts):+.1%} from {watts:g} W at 490 Ω)",
                )
            )
    return out


def _quoted_rows(rows):
    by_key = {(r["k"], r["m"], r["f"], r["R_load"]): r for r in rows}
    return [(q, by_key[(q[1], q[2], q[3], 490.0)]) for q in paper.QUOTED_POWERS if (q[1], q[2], q[3], 490.0) in by_key]


def write_report(
    folder,
    *,
    rows,
    table,
    curve,
    optimum,
    timing,
    runner_description,
    fmu_path,
    complete,
    sensitivity=None,
    realistic=None,
):
    """report.md; `realistic`: the realistic section's summary (Markdown) that links realistic.md."""
    c_of = dict(curve)
    out = []
    w = out.append
    w("# The paper's parametric study, regenerated from the FMU\n")
    w(
        "Regenerate everything with `bash build/run.sh --paper` (options: `--workers N`, "
        "`--scheduler ADDRESS` for a Dask cluster, `--out DIR`). Every number below comes out of "
        f"`{os.path.relpath(fmu_path)}` through fmpy (one instance per worker, `fmi2Reset` between runs); "
        "columns marked *closed form* are independent Python formulas used only as a cross-check.\n"
    )
    if not complete:
        w("**This run covers only a subset of the grid** (options `--panels`, `--masses`, `--loads`).\n")
    w(
        f"Run: {len(rows)} grid points x 2 simulations ({2 * len(rows)} runs) on {runner_description}; "
        + ", ".join(f"{k} {v:.2f} s" for k, v in timing.items())
        + ".\n"
    )
    w(
        "Files: `fig2_damping.png` (+ `.csv`), `table2.csv`, `table2.md`, `fig3_power.png` (the paper's "
        "20-s means), `fig3_steady.png` (steady state, 20-s means dashed), `fig3_power.csv` (k, m, f, "
        "R_load, P_mean_20s, P_steady), `grid_full.csv` (every FMU output used, with the closed-form "
        "columns), `optimum.csv`, `optimum.md`, `comfort.png`, `comfort.csv`.\n"
    )
    w("## What is computed\n")
    w(
        "- **P_mean_20s**: the FMU's `P_avg` after one 20-s `fmi2DoStep` from rest (z = z' = 0): the mean "
        "load power over 0-20 s, transient included. This is what the paper's Fig. 3 shows.\n"
        "- **P_steady**: `(E_load(t2) - E_load(t1)) / (t2 - t1)` over 10 whole periods, where t1 is the "
        "first whole period after which the slowest free mode has decayed by e^-40. Its decay rate is "
        "`c_eq / (2 m_eq)` when underdamped and the slow real root `(c_eq - sqrt(c_eq^2 - 4 m_eq k)) / "
        "(2 m_eq)` when overdamped (the light masses on the soft spring at low R_load, "
        f"{sum(1 for r in rows if r['zeta'] > 1)} of the {len(rows)} points: `c_eq / (2 m_eq)` would stop too "
        "early there), both from the FMU's `c_eq` and `m_eq` outputs. The run-up is stepped in ~10-s "
        "chunks of whole periods (see *Observations on the FMU*).\n"
        "- **a_body_rms**: RMS of the FMU's `a_body` over 8 equally spaced samples of one steady period "
        "(exact for a sinusoid); **a_w** = |Wk(f)| a_body_rms (ISO 2631-1 Wk, `python/ehsa_fmu/iso2631.py`).\n"
    )

    # --- c_eq
    w("## Equivalent damping (Fig. 2)\n")
    body = []
    worst_c = 0.0
    for r_load, printed in paper.C_EQ.items():
        ours = c_of.get(r_load)
        if ours is None:
            continue
        worst_c = max(worst_c, abs(ours - printed))
        body.append(
            [f"{r_load:g}", f"{printed:.2f}", f"{ours:.4f}", f"{ours - printed:+.4f}", f"{rel(ours, printed):+.1e}"]
        )
    w(md_table(["R_load (Ω)", "paper c_eq (N·s/m)", "FMU c_eq", "diff", "relative"], body))
    w(
        f"\nLargest deviation {worst_c:.4f} N·s/m: the paper's two values are Eq. 8 rounded to two "
        "decimals; nothing to explain. `fig2_damping.png` plots the FMU's `c_eq` at 1-Ω steps.\n"
    )

    # --- Table 2
    worst, overall, _kinds = table2_summary(table)
    w("## Natural frequencies (Table 2)\n")
    w("See `table2.md` for every cell. Largest deviation per column (FMU minus printed):\n")
    w(
        md_table(
            ["column", "largest diff", "at m (kg)", "FMU", "printed"],
            [[k, f"{d:+.4f} {u}", f"{m:g}", f"{o:.4f}", f"{p:.2f}"] for k, (d, m, o, p, u) in worst.items()],
        )
    )
    d, m, o, p, u = overall[1]
    w(
        f"\nOverall largest: {overall[0]} at m = {m:g} kg, {d:+.4f} {u} (FMU {o:.4f}, printed {p:.2f}). "
        + (
            f"Every printed cell is within {abs(d):.4f} of the FMU, inside the {paper.TABLE2_TOL} that "
            if abs(d) <= paper.TABLE2_TOL
            else f"The largest deviation, {abs(d):.4f}, is OUTSIDE the {paper.TABLE2_TOL} that "
        )
        + "docs/model-notes.md derives for a faithful reproduction. Why they differ: "
        + table2_explanation(table)
        + " The FMU's `omega_n` is sqrt(k / m_eq) with the 16.0025-kg inertance of Eq. 7.\n"
    )

    # --- quoted powers
    w("## The powers quoted for Fig. 3 (R_load = 490 Ω)\n")
    by_key = {(r["k"], r["m"], r["f"], r["R_load"]): r for r in rows}
    body = []
    notes = []
    worst_q = None
    for panel, k, m, f, watts, text in paper.QUOTED_POWERS:
        r = by_key.get((k, m, f, 490.0))
        if r is None:
            continue
        d20 = rel(r["P_mean_20s"], watts)
        if worst_q is None or abs(d20) > abs(worst_q[0]):
            worst_q = (d20, panel, m)
        body.append(
            [
                f"({panel}) {paper.spring_name(k)}, m = {m:g} kg, f = {f:g} Hz",
                f"{watts:g}",
                f"{r['P_mean_20s']:.1f}",
                _pct(d20),
                f"{r['P_steady']:.1f}",
                _pct(rel(r["P_steady"], watts)),
                f"{r['P_mean_20s'] / ETA_G**2:.0f}",
                f"{1e3 * r['z_amplitude']:.0f}",
            ]
            + (
                [
                    f"{sensitivity[(k, m, f)][1]:.1f} at {sensitivity[(k, m, f)][0]:.4f} Hz ({_pct(rel(sensitivity[(k, m, f)][1], watts))})"
                ]
                if sensitivity and (k, m, f) in sensitivity
                else []
            )
        )
        tau = 1.0 / (r["c_eq"] / (2.0 * r["m_eq"]))
        notes.append(
            f"- ({panel}) m = {m:g} kg: decay time constant 2 m_eq / c_eq = {tau:.2f} s, so 20 s is "
            f"{20.0 / tau:.1f} time constants; the 20-s mean is {r['P_mean_20s'] / r['P_steady']:.3f} of the "
            "steady mean."
        )
    w(
        md_table(
            [
                "case (text: Sect. 3)",
                "paper (W)",
                "FMU P_mean_20s (W)",
                "diff",
                "FMU P_steady (W)",
                "diff",
                "Eq. 9 as printed, no eta_g^2 (W)",
                "steady stroke amplitude (mm)",
            ]
            + (["FMU P_mean_20s with f = f_n exactly (W)"] if sensitivity else []),
            body,
        )
    )
    if worst_q:
        inside = abs(worst_q[0]) <= paper.REL_QUOTED
        w(
            f"\nLargest deviation of the 20-s means from the quoted powers: {_pct(worst_q[0])} (panel {worst_q[1]}, "
            f"m = {worst_q[2]:g} kg), {'within' if inside else 'OUTSIDE'} the {paper.REL_QUOTED:.1%} of "
            "docs/model-notes.md.\n"
        )
    w(
        "\nWhy they differ, and why these are the right numbers:\n\n"
        "1. **The 20-s window.** The paper simulated 20 s from rest and averaged the power over the "
        "whole window, start-up transient included: the FMU's 20-s means reproduce the three quoted "
        "powers within a few percent, the steady-state means do not (the soft 200-kg case is 1.8 times "
        "higher in steady state). The remaining few percent are within what the paper leaves open: it "
        "states neither its solver and step nor its initial state, its excitation frequencies are f_n "
        "rounded to 0.01 Hz (the last column: the same 20-s mean exactly at the FMU's f_n), and its "
        "values are read off a log-scale figure ('approximately 19 W'). A MATLAB fixed-step solver would "
        "also add its own error (docs/model-notes.md: forward Euler at 0.1 ms overstates the 24-kg 20-s mean "
        "by 23.5 %).\n" + "\n".join(notes) + "\n"
        "2. **Eq. 9 is misprinted twice.** It prints `z^2` where Eqs. 1-2 give the stroke *velocity* "
        "squared (with `z^2` the 'power' would be P / w^2, under 1 W for the 24-kg case, not 1253 W), and "
        "it drops `eta_g^2`, which Eq. 2 puts in the EMF. With `eta_g^2` dropped every power would be "
        f"1 / eta_g^2 = {1 / ETA_G**2:.3f} times larger (column 'Eq. 9 as printed'), far from the "
        "quoted values; with `eta_g^2` kept the electrical power equals the "
        "damper's mechanical power `c_eq z'^2` (k_t = k_e in Table 1) and the quoted values are reproduced. "
        "The FMU implements `P_load = I^2 R_load` with `I = k_e k_g eta_g theta' / (R_int + R_load)`.\n"
        "3. **'internal resistance equal to 490 Ω'** in the text of Fig. 3c means the load resistance "
        "(R_int is 10.2 Ω in Table 1).\n"
        "4. **'power peaks at approximately 490 Ω'** (Fig. 3a, 24 kg): 490 Ω is only the end of the range "
        "plotted. The power rises monotonically to it; the true optimum load (below) is far beyond.\n"
    )

    # --- qualitative claims
    w("## The paper's statements about Fig. 3, checked\n")

    best = defaultdict(dict)
    for r in rows:
        for key in ("P_mean_20s", "P_steady"):
            cur = best[(r["panel"], key)].get(r["m"])
            if cur is None or r[key] > cur[key]:
                best[(r["panel"], key)][r["m"]] = r
    body = []
    for panel, _spring, k, f in paper.PANELS:
        if (panel, "P_mean_20s") not in best:
            continue
        b20 = best[(panel, "P_mean_20s")]
        bss = best[(panel, "P_steady")]
        top20 = max(b20.values(), key=lambda r: r["P_mean_20s"])
        topss = max(bss.values(), key=lambda r: r["P_steady"])
        at_end = [f"{m:g}" for m, r in sorted(b20.items()) if r["R_load"] == max(x["R_load"] for x in rows)]
        over = sorted({f"{r['m']:g}" for r in rows if r["panel"] == panel and r["zeta"] > 1.0}, key=float)
        body.append(
            [
                panel_title(panel, k, f),
                f"{top20['m']:g} kg, {top20['P_mean_20s']:.4g} W at {top20['R_load']:g} Ω",
                f"{topss['m']:g} kg, {topss['P_steady']:.4g} W at {topss['R_load']:g} Ω",
                ", ".join(at_end) or "none",
                ", ".join(over) or "none",
            ]
        )
    w(
        md_table(
            [
                "panel",
                "largest 20-s mean in 10-490 Ω",
                "largest steady mean",
                "masses whose 20-s max is at the range end",
                "masses overdamped (zeta > 1) somewhere in 10-490 Ω",
            ],
            body,
        )
    )
    w(
        "\nEach statement judged on the numbers above (`verdicts` in `python/ehsa_fmu/study/report.py`); "
        + ("" if complete else "on this subset of the grid, 'the most' means among the masses run; ")
        + "the 20-s means are the paper's quantity:\n"
    )
    for panel, statement, verdict, evidence in verdicts(rows):
        w(f"- ({panel}) '{statement}': **{verdict}**. {evidence[:1].upper()}{evidence[1:]}.")
    w("")

    # --- optimum
    if optimum:
        w("## Beyond the paper: optimum load resistance (steady state)\n")
        w(
            "For each panel and mass, `scipy.optimize.minimize_scalar` (bounded, over log10 R_load in [0, 5]) "
            "maximises the FMU's steady-state mean power; the closed form R_opt = sqrt(R_int^2 + "
            "(G w / |k - m_eq w^2|)^2), G = c_eq (R_int + R_load), is the cross-check. Full table: "
            "`optimum.md`.\n"
        )
        body = []
        for r in optimum:
            body.append(
                [
                    r["panel"],
                    f"{r['m']:g}",
                    f"{r['R_opt']:.4g}",
                    f"{r['P_peak']:.4g}",
                    f"{r['cf_R_opt']:.4g}",
                    f"{rel(r['R_opt'], r['cf_R_opt']):+.0e}",
                    f"{rel(r['P_peak'], r['cf_P_peak']):+.0e}",
                    f"{r['P_steady_490']:.4g}",
                    f"{1e3 * r['z_amplitude_at_opt']:.4g}",
                ]
            )
        w(
            md_table(
                [
                    "panel",
                    "m (kg)",
                    "R_opt (Ω)",
                    "P_peak (W)",
                    "closed-form R_opt (Ω)",
                    "R diff",
                    "P diff",
                    "P at 490 Ω (W)",
                    "stroke amplitude at R_opt (mm)",
                ],
                body,
            )
        )
        dr = max(abs(rel(r["R_opt"], r["cf_R_opt"])) for r in optimum)
        dp = max(abs(rel(r["P_peak"], r["cf_P_peak"])) for r in optimum)
        outside = [r for r in optimum if r["R_opt"] > 490.0]
        inside = [r for r in optimum if r["R_opt"] <= 490.0]
        text = (
            f"\nOptimiser vs closed form: R_opt within {dr:.1e} relative (the maximum is flat: P is known to "
            f"~1e-12, so R only to ~1e-6), P_peak within {dp:.1e}. "
            f"{len(outside)} of the {len(optimum)} optima lie above the paper's 490 Ω, the (near-)resonant "
            "cases where |k - m_eq w^2| is small: "
            + "; ".join(
                f"({r['panel']}) {r['m']:g} kg: {r['R_opt']:.3g} Ω, {r['P_peak']:.3g} W, stroke amplitude "
                f"{r['z_amplitude_at_opt']:.2g} m"
                for r in outside
            )
            + ". That is the linear model at resonance with nothing but electrical damping: no stroke limit, "
            "end stops, friction or saturation, so these optima are not physical for a real strut. "
        )
        if inside:
            text += (
                f"Off resonance the optimum is low, {min(r['R_opt'] for r in inside):.3g} to "
                f"{max(r['R_opt'] for r in inside):.3g} Ω, tending to R_int = 10.2 Ω (impedance matching) far "
                "from resonance, at or below the bottom of the paper's 10-490 Ω.\n"
            )
        w(text)

    # --- comfort
    w("## Beyond the paper: harvest versus comfort\n")
    w(
        "`comfort.png` plots the steady-state load power against the ISO 2631-1 Wk-weighted RMS body "
        "acceleration a_w = |Wk(f)| a_body_rms, each curve running over R_load = 10-490 Ω, on the comfort "
        "bands of ISO 2631-1 Annex C. Wk is built from the standard's filter definition "
        "(`python/ehsa_fmu/iso2631.py`; |Wk| = "
        + ", ".join(f"{iso2631.wk(f):.3f} at {f:g} Hz" for _p, _s, _k, f in paper.PANELS)
        + ").\n"
    )
    body = []
    for panel, _spring, k, f in paper.PANELS:
        sel = [r for r in rows if r["panel"] == panel]
        for m in sorted({r["m"] for r in sel}):
            s_ = [r for r in sel if r["m"] == m]
            lo, hi = s_[0], s_[-1]
            body.append(
                [
                    panel,
                    f"{m:g}",
                    f"{lo['a_w_rms']:.3g} / {hi['a_w_rms']:.3g}",
                    f"{lo['P_steady']:.3g} / {hi['P_steady']:.3g}",
                    f"{iso2631.comfort_reaction(lo['a_w_rms'])} / {iso2631.comfort_reaction(hi['a_w_rms'])}",
                ]
            )
    r_lo, r_hi = min(r["R_load"] for r in rows), max(r["R_load"] for r in rows)
    w(
        md_table(
            [
                "panel",
                "m (kg)",
                f"a_w at {r_lo:g} / {r_hi:g} Ω (m/s²)",
                f"P_steady at {r_lo:g} / {r_hi:g} Ω (W)",
                "ISO 2631-1 Annex C reaction",
            ],
            body,
        )
    )
    w("\nThe most power each spring harvests (grid points, steady state) while a_w stays below a comfort bound:\n")
    body = []
    for bound in (0.315, 0.63, 1.0, 2.0, math.inf):
        line = [f"a_w < {bound:g} m/s²" if bound < math.inf else "no bound"]
        for spring_k in (paper.K_HARD, paper.K_SOFT):
            ok = [r for r in rows if r["k"] == spring_k and r["a_w_rms"] < bound]
            if ok:
                b_ = max(ok, key=lambda r: r["P_steady"])
                line.append(
                    f"{b_['P_steady']:.3g} W ({b_['m']:g} kg, {b_['f']:g} Hz, {b_['R_load']:g} Ω, a_w {b_['a_w_rms']:.2f})"
                )
            else:
                line.append("none")
        body.append(line)
    w(md_table(["comfort bound", "hard spring", "soft spring"], body))
    # Pareto front per curve: R_load values not beaten on both power and comfort by another.
    dominated = []
    n_curves = len({(r["panel"], r["m"]) for r in rows})
    for panel, _spring, k, f in paper.PANELS:
        sel = [r for r in rows if r["panel"] == panel]
        for m in sorted({r["m"] for r in sel}):
            s_ = [r for r in sel if r["m"] == m]
            bad = [r for r in s_ if any(o["P_steady"] > r["P_steady"] and o["a_w_rms"] < r["a_w_rms"] for o in s_)]
            if bad:
                dominated.append((panel, m, min(r["R_load"] for r in bad), max(r["R_load"] for r in bad)))
    hard = [r for r in rows if r["k"] == paper.K_HARD]
    soft = [r for r in rows if r["k"] == paper.K_SOFT]
    text = (
        "\nReading the chart: near resonance (24 kg in a, 100 kg in b, 16 kg in c, 200 kg in d) a larger "
        "R_load means less damping, so more power *and* more body motion; above resonance (heavier masses, "
        "vibration isolation) a larger R_load lowers both. "
        f"On {n_curves - len(dominated)} of the {n_curves} curves every R_load of the grid is a genuine "
        "trade-off (more power only with more acceleration). "
    )
    if dominated:
        text += (
            "Exceptions, where some loads are beaten on both counts by another load of the same curve "
            "(power past its maximum while the acceleration still grows): "
            + "; ".join(f"({p}) {m:g} kg, {lo:g}-{hi:g} Ω" for p, m, lo, hi in dominated)
            + ". "
        )
    if hard:
        text += f"The hard spring never gets below a_w = {min(r['a_w_rms'] for r in hard):.2f} m/s². "
    if soft:
        quiet = [r for r in soft if r["a_w_rms"] < 0.315]
        if quiet:
            b_ = max(quiet, key=lambda r: r["P_steady"])
            text += (
                f"The soft spring's best 'not uncomfortable' point harvests {b_['P_steady']:.3g} W "
                f"({b_['m']:g} kg at {b_['f']:g} Hz, R_load = {b_['R_load']:g} Ω): a heavy body well above "
                "resonance stays almost still and the damper sees the whole base motion, so a low R_load "
                "(strong damping, near R_int) harvests it. "
            )
    for name, sel in (("hard", hard), ("soft", soft)):
        if not sel:
            continue
        top = max(r["P_steady"] for r in sel)
        ok = [r["P_steady"] for r in sel if r["a_w_rms"] < 0.63]
        if ok:
            text += f"Keeping a_w below 0.63 m/s² costs the {name} spring a factor {top / max(ok):.3g} in power. "
    heads = [row for _q, row in _quoted_rows(rows)]
    if heads:
        text += (
            "The paper's three quoted cases have a_w = "
            + ", ".join(f"{r['a_w_rms']:.3g}" for r in heads)
            + " m/s² ("
            + ", ".join(sorted({iso2631.comfort_reaction(r["a_w_rms"]) for r in heads}))
            + "). "
        )
    text += (
        "This is the comfort the paper says must be weighed, and Gillespie's point it quotes (a soft "
        "suspension for ride), now with numbers.\n"
    )
    w(text)

    if realistic:
        w(realistic)

    # --- cross-checks
    w("## Cross-checks (closed form, Python, not used for any result)\n")
    checks = []
    for a, b, label in (
        ("P_mean_20s", "cf_P_mean_20s", "20-s mean from rest, analytic integral of v^2"),
        ("P_steady", "cf_P_steady", "steady mean 0.5 c_eq R_load / (R_int + R_load) (w Z)^2"),
        ("a_body_rms", "cf_a_body_rms", "steady RMS body acceleration w^2 |A + Z| / sqrt 2"),
        ("P_steady_sampled", "P_steady", "FMU P_load sampled 8x per period vs FMU energy difference"),
    ):
        worst_rel, worst = _max_rel(rows, a, b)
        checks.append(
            [label, f"{worst_rel:.1e}", f"({worst['panel']}) m = {worst['m']:g} kg, R = {worst['R_load']:g} Ω"]
        )
    w(md_table(["quantity", "largest relative deviation over the grid", "at"], checks))

    # --- the Rust-native sweep
    w("\n## The Rust-native sweep\n")
    rust_csv = os.path.join(folder, "fig3_power_rust.csv")
    text = (
        "`cargo run --release --example paper_sweep` runs the same grid on the physics core "
        "(`ballscrew_ehsa::physics::Harvester`) with the same communication points, and writes "
        "`fig3_power_rust.csv` with the columns of `fig3_power.csv` (tests/python/test_paper_study.py "
        "checks a subset to 1e-9 relative). "
    )
    if os.path.isfile(rust_csv):
        from .outputs import read_csv

        ours = {(r["k"], r["m"], r["f"], r["R_load"]): r for r in rows}
        worst, n = 0.0, 0
        for r in read_csv(rust_csv):
            key = tuple(float(r[c]) for c in ("k", "m", "f", "R_load"))
            if key in ours:
                n += 1
                for c in ("P_mean_20s", "P_steady"):
                    worst = max(worst, abs(rel(float(r[c]), ours[key][c])))
        text += f"The `fig3_power_rust.csv` found here matches this run at {n} points, largest relative difference {worst:.1e}."
    else:
        text += "(No `fig3_power_rust.csv` here yet: run the command above to compare.)"
    w(text + "\n")

    # --- FMU observations
    w("\n## Observations on the FMU\n")
    w(
        "- One very long `fmi2DoStep` loses accuracy in proportion to its length: the README's ~1e-10 holds "
        "for a 20-s step, but the steady power read after one step of T seconds deviates from the closed "
        "form by about 2.6e-13 x T/s relative (1.3e-10 after 500 s, 2e-9 after 8000 s, 8e-9 after 32000 s; "
        "hard spring, m = 100 kg, f = 4 Hz, 490 Ω), while 10-s steps to the same time stay at ~5e-13. The "
        "cause is the repeated squaring of the step's matrix exponential (error ~ 2^doublings eps). This "
        "study therefore steps the run-up in ~10-s chunks. Reproducer: `python examples/paper_study.py "
        "--check-long-step`.\n"
    )
    text = "\n".join(out)
    with open(os.path.join(folder, "report.md"), "w") as fh:
        fh.write(text)
    return text
