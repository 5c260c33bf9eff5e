"""The paper's whole parametric study, regenerated from the packaged FMU through fmpy.

    bash build/run.sh --paper [--workers N] [--scheduler ADDRESS] [--out DIR] ...

writes into target/paper/: fig2_damping.png, table2.csv, table2.md, fig3_power.png,
fig3_steady.png, fig3_power.csv, grid_full.csv, optimum.csv, optimum.md, comfort.png,
comfort.csv and report.md (the paper's printed figures beside ours, and why they differ),
and, beyond the paper, realistic.md with realistic_fig3.png, realistic_efficiency.png and
their CSVs: the harvester with +-50 mm end stops and a 12-V battery behind a diode bridge
(the FMU's extensions; --no-realistic skips it).

The simulations run in parallel on a local process pool (all cores by default), or with
--scheduler on a Dask distributed cluster, with the same code. The library is
ehsa_fmu.study (python/ehsa_fmu/study/, installed into target/venv by build/venv.sh).
"""

import argparse
import os
import time

from ehsa_fmu import paths
from ehsa_fmu import reference as ref
from ehsa_fmu.study import outputs, paper, parallel, realistic, realistic_report, report, study
from ehsa_fmu.study import runs as fmu_mod

DEFAULT_FMU = str(paths.fmu("BallScrewEHSA"))
DEFAULT_OUT = str(paths.TARGET / "paper")


def _floats(text):
    return tuple(float(x) for x in text.split(",") if x.strip())


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=DEFAULT_FMU, help="the FMU (default target/fmu/BallScrewEHSA.fmu)")
    ap.add_argument("--out", default=DEFAULT_OUT, help="output folder (default target/paper)")
    ap.add_argument(
        "--workers", type=int, default=None, help="local worker processes (default: all cores; 1: in process)"
    )
    ap.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run on a Dask distributed cluster, e.g. tcp://127.0.0.1:8786 (then --workers is ignored)",
    )
    ap.add_argument("--panels", default="abcd", help="Fig. 3 panels to run, e.g. ad (default abcd)")
    ap.add_argument("--masses", type=_floats, default=paper.MASSES, help="comma-separated sprung masses, kg")
    ap.add_argument("--loads", type=_floats, default=paper.LOADS, help="comma-separated load resistances, Ohm")
    ap.add_argument("--no-optimum", action="store_true", help="skip the optimum-load searches")
    ap.add_argument(
        "--no-realistic", action="store_true", help="skip the realistic section (stroke limit, battery, bench)"
    )
    ap.add_argument("--no-progress", action="store_true", help="no progress bars")
    ap.add_argument(
        "--check-long-step",
        action="store_true",
        help="only show how one long doStep's error grows with its length (a reproducer)",
    )
    return ap.parse_args(argv)


def run_study(
    out=DEFAULT_OUT,
    fmu_path=DEFAULT_FMU,
    workers=None,
    scheduler=None,
    panels="abcd",
    masses=paper.MASSES,
    loads=paper.LOADS,
    optimum=True,
    progress=True,
    realistic_section=False,
):
    """Runs the study and writes every file into `out`. Returns the results (dict).
    realistic_section: also the realistic harvester (realistic.md; the command line's default)."""
    if not os.path.isfile(fmu_path):
        raise SystemExit(f"{paths.relative(fmu_path)} is missing: run `cargo fmu` first (build/run.sh does)")
    os.makedirs(out, exist_ok=True)
    blob = fmu_mod.fmu_blob(fmu_path)
    panel_list = study.panels(panels)
    timing = {}
    t_all = time.perf_counter()
    with parallel.Runner(blob, workers=workers, scheduler=scheduler, progress=progress) as runner:
        description = runner.description
        t = time.perf_counter()
        rows = study.run_grid(runner, panel_list, masses, loads)
        timing["grid"] = time.perf_counter() - t
        opt_rows = []
        if optimum:
            t = time.perf_counter()
            opt_rows = study.run_optimum(runner, panel_list, masses)
            timing["optimum searches"] = time.perf_counter() - t
        real = run_realistic(runner, panel_list, masses, optimum) if realistic_section else None
        if real:
            timing["realistic section"] = real["timing"]["total"]
    t = time.perf_counter()
    table = study.table2(blob)
    curve = study.damping_curve(blob)
    outputs.write_csv(os.path.join(out, "fig3_power.csv"), rows, outputs.FIG3_COLUMNS)
    outputs.write_csv(os.path.join(out, "grid_full.csv"), rows, outputs.GRID_COLUMNS)
    outputs.write_table2(out, table)
    outputs.fig2(out, curve)
    # The FMU's f_n for the legends.
    natural = {(paper.K_SOFT, o[0]): o[2] for o, _p in table} | {(paper.K_HARD, o[0]): o[4] for o, _p in table}
    outputs.fig3(out, rows, natural=natural)
    outputs.fig3(
        out,
        rows,
        key="P_steady",
        second="P_mean_20s",
        name="fig3_steady.png",
        natural=natural,
        title="Steady-state mean load power (solid) and 0–20 s mean from rest (dashed), A = 10 mm",
    )
    comfort_rows = outputs.comfort(out, rows, natural=natural)
    if opt_rows:
        outputs.write_optimum(out, opt_rows)
    timing["tables and figures"] = time.perf_counter() - t
    timing["total"] = time.perf_counter() - t_all
    if real:
        t = time.perf_counter()
        real["text"], real["key"] = realistic_report.write(
            out,
            fig3_rows=real["fig3"],
            optimum_rows=real["optimum"],
            efficiency_rows=real["efficiency"],
            reference=real["reference"],
            timing=real["timing"],
            runner_description=description,
        )
        timing["realistic files"] = real["timing"]["files"] = time.perf_counter() - t
        timing["total"] = time.perf_counter() - t_all
    complete = len(panel_list) == 4 and tuple(masses) == paper.MASSES and tuple(loads) == paper.LOADS
    report.write_report(
        out,
        rows=rows,
        table=table,
        curve=curve,
        optimum=opt_rows,
        timing=timing,
        runner_description=description,
        fmu_path=fmu_path,
        complete=complete,
        sensitivity=study.quoted_sensitivity(blob),
        realistic=real and realistic_report.summary(real["key"]),
    )
    return {
        "realistic": real,
        "rows": rows,
        "table2": table,
        "damping": curve,
        "optimum": opt_rows,
        "comfort": comfort_rows,
        "timing": timing,
        "runner": description,
    }


def run_realistic(runner, panel_list, masses, optimum=True):
    """The realistic section's runs (ehsa_fmu.study.realistic): results and timing (dict)."""
    timing = {}
    t_all = t = time.perf_counter()
    fig3_rows = realistic.run_fig3(runner, panel_list, masses)
    timing["Fig. 3 runs"] = time.perf_counter() - t
    t = time.perf_counter()
    opt_rows = realistic.run_optimum(runner, panel_list) if optimum else []
    timing["optimum searches"] = time.perf_counter() - t
    t = time.perf_counter()
    eff_rows = realistic.run_efficiency(runner)
    timing["bench"] = time.perf_counter() - t
    t = time.perf_counter()
    reference = realistic.reference_check(runner.blob)
    timing["scipy reference"] = time.perf_counter() - t
    timing["total"] = time.perf_counter() - t_all
    res = {"fig3": fig3_rows, "optimum": opt_rows, "efficiency": eff_rows, "reference": reference, "timing": timing}
    return res


def check_long_step(fmu_path):
    """Reproducer: the steady power after ONE doStep of T seconds vs after 10-s steps,
    both against the closed form (hard spring, m = 100 kg, f = 4 Hz, R_load = 490 Ohm)."""
    f = fmu_mod.StudyFmu(fmu_path)
    k, m, fr, r = paper.K_HARD, 100.0, 4.0, 490.0
    exact = ref.steady_power(paper.params(k, m, fr), r)
    print("closed-form steady power (cross-check):", exact, "W")
    print(f"{'T (s)':>8} {'one step: rel. error':>22} {'10-s steps: rel. error':>24}")
    for total in (20.0, 100.0, 500.0, 2000.0, 8000.0, 32000.0):
        errors = []
        for chunk in (total, 10.0):
            f.start(k, m, fr, r)
            for i in range(1, int(round(total / chunk)) + 1):
                f.step_to(i * chunk)
            e1 = f.get("E_load")
            f.step_to(total + 10.0 / fr)
            e2 = f.get("E_load")
            errors.append((e2 - e1) / (10.0 / fr) / exact - 1.0)
        print(f"{total:8g} {errors[0]:22.2e} {errors[1]:24.2e}")
    print("(at T = 20 s the transient is still there: both columns show it, equally)")
    f.close()


def main(argv=None):
    args = parse_args(argv)
    if args.check_long_step:
        check_long_step(args.fmu)
        return
    res = run_study(
        out=args.out,
        fmu_path=args.fmu,
        workers=args.workers,
        scheduler=args.scheduler,
        panels=args.panels,
        masses=args.masses,
        loads=args.loads,
        optimum=not args.no_optimum,
        progress=not args.no_progress,
        realistic_section=not args.no_realistic,
    )
    rows = res["rows"]
    print(
        f"\n{len(rows)} grid points, {2 * len(rows)} simulations on {res['runner']}: "
        + ", ".join(f"{k} {v:.2f} s" for k, v in res["timing"].items())
    )
    for q, row in study.quoted(rows):
        _p, _k, m, f, watts, text = q
        print(
            f"  {text}: paper {watts:g} W, FMU 20-s mean {row['P_mean_20s']:.1f} W "
            f"({(row['P_mean_20s'] - watts) / watts:+.1%}), steady {row['P_steady']:.1f} W"
        )
    real = res["realistic"]
    if real:
        print("realistic section: " + ", ".join(f"{k} {v:.2f} s" for k, v in real["timing"].items()))
    print(f"wrote {os.path.relpath(args.out)}/: " + ", ".join(sorted(os.listdir(args.out))))


if __name__ == "__main__":
    main()
