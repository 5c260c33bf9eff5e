"""The scipy reference of the extended physics (python/ehsa_fmu/extended_reference.py)
against the table the Rust tests compare the exact stepper with
(physics/tests/data/extended_reference.txt): a regenerated table that drifted would leave
the Rust tests checking against stale numbers; and the FMU through fmpy against the table."""

import numpy as np
from ehsa_fmu import extended_reference as xref
from ehsa_fmu import paths

TABLE = paths.ROOT / "physics" / "tests" / "data" / "extended_reference.txt"


def rows(text):
    out = {}
    for line in text.splitlines():
        if not line.startswith("#"):
            words = line.split()
            out[(words[0], float(words[1]))] = np.array([float(w) for w in words[2:]])
    return out


def test_the_committed_table_is_what_the_reference_computes():
    committed, fresh = rows(TABLE.read_text()), rows(xref.table())
    assert committed.keys() == fresh.keys()
    for key, row in fresh.items():
        # Same pinned scipy: only the platform's rounding differs (1e-12 of the scales).
        scales = np.array([0.05, 2.0] + [row[2]] * 7)
        assert np.all(np.abs(committed[key] - row) < 1e-9 * scales), key


def test_the_reference_balances_its_energy():
    # Independent of the Rust stepper: the balance of docs/model-notes.md Sect. 9 on the
    # reference's own quadratures, to its rtol of 1e-12 (1e-9 of E_in with margin).
    p = xref.PAPER
    for name, ext in xref.CASES.items():
        model = xref.Model(ext)
        z, v, e_in, *sinks = model.run([2.0])[0]

        def stored(t, z, v, i):
            yv, _ = model.base(t)
            over = max(abs(z) - ext["stroke_max"], 0.0) if ext["stroke_max"] > 0.0 else 0.0
            # model.b: the rotating parts' inertance (lossless with efficiency_model 1).
            kinetic = 0.5 * p["m"] * (yv + v) ** 2 + 0.5 * model.b * v * v
            return kinetic + 0.5 * p["k"] * z * z + 0.5 * ext["k_stop"] * over**2 + 0.5 * ext["L_coil"] * i * i

        gained = stored(2.0, z, v, model.final_current) - stored(0.0, 0.0, 0.0, 0.0)
        assert abs(sum(sinks) + gained - e_in) < 1e-9 * e_in, name
        if ext["efficiency_model"] == 1:
            # The power through gearhead and screw turns about each reversal (27 cycles in
            # 2 s at 6.81 Hz): a reference that never switched would check one direction only.
            assert model.power_switches > 20, (name, model.power_switches)


def test_sticking_happens_in_the_friction_case():
    # 400 N static friction against the 440 N the sine drives with: sliding, the rod must
    # come to rest and stick, which a reference without the stuck regime would miss.
    model = xref.Model(xref.CASES["sticky"])
    model.run([2.0])
    assert model.sticks > 0


def test_the_fmu_through_fmpy_agrees_with_the_table(make_slave):
    # BallScrewEHSA.fmu with each case's extensions, 1-ms steps: the scipy reference's own
    # error is a few 1e-10 of each scale over 2 s, so 1e-7 of the scale is margin.
    table = rows(TABLE.read_text())
    for name, ext in xref.CASES.items():
        changed = {k: v for k, v in ext.items() if v != xref.OFF[k]}
        fmu = make_slave().init(**changed)
        done = 0
        for t in xref.TIMES:
            steps = round(t / 1e-3)
            fmu.run(steps - done, 1e-3, record=[])
            done = steps
            ours = np.array(fmu.get(*xref.COLUMNS))
            row = table[(name, t)]
            scales = np.array([0.05, 2.0] + [row[2]] * 7)
            assert np.all(np.abs(ours - row) < 1e-7 * scales), (name, t, ours - row)
