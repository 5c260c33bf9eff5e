"""The realistic section of the paper's study (ehsa_fmu.study.realistic, realistic_report),
on short horizons and a few points: the FMU's extended runs against independent checks
(closed forms, the scipy reference, the energy balance), the stroke-limited optimum, and
the files the section writes."""

import importlib.util
import math

import pytest
from ehsa_fmu import paths
from ehsa_fmu import reference as ref
from ehsa_fmu.study import paper, parallel, realistic, realistic_report
from ehsa_fmu.study.runs import fmu_blob, instance

# The issue's tolerance for the scipy reference (measured here ~3e-12).
REL_REFERENCE = 1e-7
# The issue's balance tolerance (measured ~1e-12 of E_in on 20-s runs with stops).
REL_BALANCE = 1e-9
# The FMU is exact at any step: the linear 20-s mean agrees with the closed form ~1e-13;
# 1e-9 as in test_paper_study.py.
REL_CLOSED_FORM = 1e-9
# The bench's body (1e6 kg on 1 N/m) moves by ~4e-4 of the stroke; the efficiency then
# differs from the closed form of an exact sinusoid by ~1e-5 (measured <= 1e-5): 1e-4.
ETA_TOL = 1e-4


def _load_script(path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def blob(fmu_path):
    return fmu_blob(fmu_path)


@pytest.fixture(scope="module")
def fmu(blob):
    return instance(blob)


def test_the_emf_constant_and_threshold_are_the_issues():
    """Table 1 gives ~187 V per m/s at the rod and, with 12 V + 2 x 0.7 V, ~72 mm/s."""
    assert realistic.emf_per_velocity() == pytest.approx(186.64, abs=0.01)
    assert realistic.threshold_velocity() == pytest.approx(13.4 / 186.64, rel=1e-4)


@pytest.mark.parametrize("factor", [0.98, 1.02])
def test_the_bridge_conducts_only_above_the_threshold_velocity(fmu, factor):
    """On the bench the peak stroke velocity is A w: 2 % below the threshold no charge at
    all, 2 % above some, and the efficiency is the closed form's."""
    a = 0.01
    f = factor * realistic.threshold_velocity() / (2.0 * math.pi * a)
    row = realistic.bench(fmu, a, f, periods=2)
    if factor < 1.0:
        assert row["dE_bat"] == 0.0 and row["dE_diode"] == 0.0 and row["eta"] == 0.0
    else:
        assert row["dE_bat"] > 0.0
        assert row["eta"] == pytest.approx(realistic.bench_efficiency(a, f), abs=ETA_TOL)
    assert abs(row["z_max"] / a - 1.0) < 1e-3  # the stroke is the imposed one


@pytest.mark.parametrize("a, f", [(0.01, 2.0), (0.04, 8.0)])
def test_bench_efficiency_is_the_closed_form(fmu, a, f):
    row = realistic.bench(fmu, a, f, periods=2)
    assert row["eta"] == pytest.approx(realistic.bench_efficiency(a, f), abs=ETA_TOL)
    assert abs(row["balance"]) < REL_BALANCE


def test_the_linear_bench_is_the_resistor_ratio(fmu):
    """The paper's model loses nothing but R_int: eta = R_load / (R_int + R_load)."""
    row = realistic.bench(fmu, 0.01, 3.0, realistic.CONFIGS["linear"], periods=2)
    assert row["eta"] == pytest.approx(490.0 / (490.0 + paper.R_INT), rel=1e-9)


def test_extensions_off_is_the_papers_model(fmu):
    k, m, f = paper.K_HARD, 24.0, 6.81
    row = realistic.run(fmu, k, m, f, 490.0, realistic.CONFIGS["linear"], window=2.0)
    exact = ref.mean_power_from_rest(paper.params(k, m, f), 490.0, 2.0)
    assert row["P_harvest"] == pytest.approx(exact, rel=REL_CLOSED_FORM)
    assert row["E_stop"] == 0.0 and row["E_bat"] == 0.0


@pytest.mark.parametrize("config", ["stops", "battery", "bridge"])
def test_stroke_limited_runs_balance_and_stay_near_the_limit(fmu, config):
    """The resonant 24-kg case, 3 s: the linear stroke passes 50 mm by then (so the stops work),
    the balance holds, and the stops hold the stroke near +-50 mm."""
    k, m, f = paper.K_HARD, 24.0, 6.81
    row = realistic.run(fmu, k, m, f, 490.0, realistic.CONFIGS[config], window=3.0)
    assert abs(row["balance"]) < REL_BALANCE
    assert row["z_max"] < realistic.STROKE_MAX + 0.01  # a 1-kN/mm stop lets through a few mm
    if config != "battery":
        linear = realistic.run(fmu, k, m, f, 490.0, realistic.CONFIGS["linear"], window=3.0)
        assert linear["z_max"] > realistic.STROKE_MAX and row["E_stop"] > 0.0
        assert row["P_harvest"] < linear["P_harvest"]
    else:
        assert row["E_bat"] > 0.0 and row["P_charge"] < row["P_harvest"]


def test_the_fmu_agrees_with_the_scipy_reference_on_the_papers_case_c(blob):
    for t, name, got, expected in realistic.reference_check(blob, times=(0.5,)):
        assert abs(got - expected) <= REL_REFERENCE * max(abs(expected), 1e-6), (t, name, got, expected)


def test_the_stroke_limited_linear_optimum_is_where_the_stroke_reaches_the_limit():
    """With z_max = 1e-4 R and P = R / (1 + (R / 1000)^2): unconstrained optimum R = 1000 with
    z_max = 0.1, so the limited one is R = 500 (z_max = 0.05)."""

    def evaluate(u):
        r = 10.0**u
        return {"z_max": 1e-4 * r, "P_harvest": r / (1.0 + (r / 1000.0) ** 2)}

    out = realistic._stroke_limited_linear(evaluate, 3.0, evaluate(3.0), 0.0, 5.0)
    assert out["limited_R"] == pytest.approx(500.0, rel=1e-5)
    assert out["limited_z_max"] == pytest.approx(0.05, rel=1e-5)
    inside = realistic._stroke_limited_linear(evaluate, 2.0, evaluate(2.0), 0.0, 5.0)
    assert inside["limited_R"] == pytest.approx(100.0)


def test_the_optimum_with_stops_is_near_the_stroke_limited_linear_one(blob):
    """The paper's case c (16 kg at 2.92 Hz, resonant): the linear optimum's stroke is far
    beyond 50 mm; with the stops and a bridge the optimum load is within 5 % of the linear
    load whose stroke is 50 mm (measured 1 %), and its power within 5 % (measured 1 %). Into
    a battery, the best voltage (measured 154 V) charges several times more than 12 V (1.9 W
    against 21.5 W measured) and takes the stroke to the limit. Narrow ranges and a coarse
    xatol keep it to ~30 runs."""
    item = ("c", paper.K_SOFT, 16.0, 2.92, (100.0, 1.0e4), (30.0, 1000.0), 0.03)
    row = realistic.optimum_task(item, blob)
    assert row["linear_z_max"] > 4.0 * realistic.STROKE_MAX
    assert row["limited_z_max"] == pytest.approx(realistic.STROKE_MAX, rel=1e-4)
    assert row["limited_P"] < row["linear_P_opt"]
    assert row["bridge_R_opt"] == pytest.approx(row["limited_R"], rel=0.05)
    assert row["bridge_P_opt"] == pytest.approx(row["limited_P"], rel=0.05)
    assert row["bridge_z_max"] < realistic.STROKE_MAX + 0.005
    at_12 = realistic.run(instance(blob), paper.K_SOFT, 16.0, 2.92, 490.0, realistic.BATTERY)
    assert 100.0 < row["battery_V_opt"] < 250.0
    assert row["battery_P_opt"] > 5.0 * at_12["P_harvest"]
    assert row["battery_z_max"] == pytest.approx(realistic.STROKE_MAX, rel=0.05)
    assert all(isinstance(row[c], float) for c in ("linear_R_opt", "limited_R", "bridge_R_opt", "battery_V_opt"))


def test_the_section_writes_its_files_and_report_md_links_them(fmu_path, tmp_path, monkeypatch):
    """One panel, one mass, two loads, a small bench; no optimum."""
    monkeypatch.setattr(realistic, "BENCH_FREQUENCIES", (1.0, 4.0))
    monkeypatch.setattr(realistic, "BENCH_AMPLITUDES", (0.01,))
    monkeypatch.setattr(realistic, "REFERENCE_TIMES", (0.5,))
    monkeypatch.setattr(realistic, "LOADS", (10.0, 490.0))
    script = _load_script(paths.ROOT / "examples" / "paper_study.py")
    blob = fmu_blob(fmu_path)
    panel_list = [p for p in paper.PANELS if p[0] == "c"]
    with parallel.Runner(blob, workers=1, progress=False) as runner:
        real = script.run_realistic(runner, panel_list, (16.0,), optimum=False)
    text, key = realistic_report.write(
        str(tmp_path),
        fig3_rows=real["fig3"],
        optimum_rows=real["optimum"],
        efficiency_rows=real["efficiency"],
        reference=real["reference"],
        timing=real["timing"],
        runner_description="test",
    )
    for name in ("realistic.md", "realistic_fig3.png", "realistic_efficiency.png", "realistic_fig3.csv"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert {r["config"] for r in real["fig3"]} == {"stops", "battery", "linear"}
    assert len(real["fig3"]) == 2 + 1 + 1
    # The quoted 19-W case: the linear run is the closed form; into the battery much less.
    p_lin, p_stop, p_bat, _z = key["quoted_c"]
    assert p_lin == pytest.approx(ref.mean_power_from_rest(paper.params(paper.K_SOFT, 16.0, 2.92), 490.0), rel=1e-9)
    assert p_stop == pytest.approx(p_lin, rel=1e-9)  # its 42-mm stroke never reaches the stops
    assert 0.0 < p_bat < p_lin
    assert key["balance_worst"] < REL_BALANCE and key["reference_worst"] < REL_REFERENCE
    assert "## Checks" in text and "0.896" in text
    summary = realistic_report.summary(key)
    assert "`realistic.md`" in summary and "(c) quoted case" in summary
