//! The paper's Fig. 3 grid on the physics core directly, without the FMU:
//! `cargo run --release --example paper_sweep -- [OUT.csv] [--panels abcd]
//! [--masses 16,24,...] [--loads 10,20,...]`.
//!
//! Writes the columns of `target/paper/fig3_power.csv` (`k, m, f, R_load,
//! P_mean_20s, P_steady`; default output `target/paper/fig3_power_rust.csv`)
//! by the very same communication points as `examples/paper_study.py` drives
//! the FMU with (`ehsa_study/fmu.py`): one 20-s step from rest for the 20-s
//! mean; for the steady state, chunks of whole periods up to the first whole
//! period `t1` after which the slowest free mode has decayed by e^-40, eight
//! steps of an eighth of a period, then one step to `t2 = t1 + 10 T`, and
//! `(E_load(t2) - E_load(t1)) / (t2 - t1)`. Each step sets the time to the
//! importer's communication point first, as the FMU's `fmi2DoStep` does, so
//! the two CSVs agree to rounding (the test asks for 1e-9 relative).

use ballscrew_ehsa::physics::{Harvester, Inputs, K_HARD, K_SOFT, Params, Quantity};
use std::fmt::Write as _;
use std::time::Instant;

const AMPLITUDE: f64 = 0.010;
const WINDOW: f64 = 20.0;
const MASSES: [f64; 8] = [16.0, 24.0, 100.0, 200.0, 250.0, 300.0, 500.0, 600.0];
const PANELS: [(char, f64, f64); 4] = [
    ('a', K_HARD, 6.81),
    ('b', K_HARD, 4.00),
    ('c', K_SOFT, 2.92),
    ('d', K_SOFT, 1.12),
];
// The constants of ehsa_study/fmu.py.
const TRANSIENT_DECAY: f64 = 40.0;
const SAMPLES_PER_PERIOD: usize = 8;
const STEADY_PERIODS: f64 = 10.0;
const CHUNK_SECONDS: f64 = 10.0;

/// A run from rest at t = 0, stepped like an FMI importer.
struct Run {
    h: Harvester,
    time: f64,
}

impl Run {
    fn new(k: f64, m: f64, f: f64, r_load: f64) -> Self {
        let params = Params {
            m,
            k,
            frequency: f,
            amplitude: AMPLITUDE,
            ..Params::PAPER
        };
        let inputs = Inputs {
            r_load,
            ..Inputs::PAPER
        };
        Self {
            h: Harvester::new(params, inputs, 0.0),
            time: 0.0,
        }
    }

    /// `fmi2DoStep(currentCommunicationPoint = self.time, step = t - self.time)`.
    fn step_to(&mut self, t: f64) {
        self.h.time = self.time;
        self.h.step(t - self.time);
        self.time = t;
    }

    fn get(&self, q: Quantity) -> f64 {
        self.h.quantity(q)
    }
}

/// `slowest_decay_rate` of ehsa_study/fmu.py.
fn slowest_decay_rate(c_eq: f64, m_eq: f64, k: f64) -> f64 {
    let disc = c_eq * c_eq - 4.0 * m_eq * k;
    if disc <= 0.0 {
        c_eq / (2.0 * m_eq)
    } else {
        2.0 * k / (c_eq + disc.sqrt())
    }
}

fn mean_power_20s(k: f64, m: f64, f: f64, r: f64) -> f64 {
    let mut run = Run::new(k, m, f, r);
    run.step_to(WINDOW);
    run.get(Quantity::PAvg)
}

fn steady_power(k: f64, m: f64, f: f64, r: f64) -> f64 {
    let mut run = Run::new(k, m, f, r);
    let (c_eq, m_eq) = (run.get(Quantity::CEq), run.get(Quantity::MEq));
    let sigma = slowest_decay_rate(c_eq, m_eq, k);
    // Integers held in f64, as Python's ints enter its float arithmetic.
    let n1 = (TRANSIENT_DECAY * f / sigma).ceil();
    let nc = (CHUNK_SECONDS * f).ceil();
    let chunks = ((n1 as i64 - 1) / nc as i64) as usize;
    for j in 1..=chunks {
        run.step_to((j as f64 * nc) / f);
    }
    let t1 = n1 / f;
    run.step_to(t1);
    let e1 = run.get(Quantity::ELoad);
    for j in 1..=SAMPLES_PER_PERIOD {
        run.step_to((n1 + j as f64 / SAMPLES_PER_PERIOD as f64) / f);
    }
    let t2 = (n1 + STEADY_PERIODS) / f;
    run.step_to(t2);
    let e2 = run.get(Quantity::ELoad);
    (e2 - e1) / (t2 - t1)
}

fn parse_list(text: &str) -> Vec<f64> {
    text.split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| s.trim().parse().unwrap_or_else(|_| panic!("not a number: {s}")))
        .collect()
}

fn main() {
    let mut out = String::from("target/paper/fig3_power_rust.csv");
    let mut panels = String::from("abcd");
    let mut masses = MASSES.to_vec();
    let mut loads: Vec<f64> = (1..=49).map(|i| 10.0 * i as f64).collect();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |name: &str| args.next().unwrap_or_else(|| panic!("{name} needs a value"));
        match arg.as_str() {
            "--panels" => panels = value("--panels"),
            "--masses" => masses = parse_list(&value("--masses")),
            "--loads" => loads = parse_list(&value("--loads")),
            "-h" | "--help" => {
                println!("paper_sweep [OUT.csv] [--panels abcd] [--masses 16,24,..] [--loads 10,20,..]");
                return;
            }
            other if !other.starts_with("--") => out = other.to_string(),
            other => panic!("unknown option {other}"),
        }
    }
    let start = Instant::now();
    let mut csv = String::from("k,m,f,R_load,P_mean_20s,P_steady\n");
    let mut n = 0;
    for (panel, k, f) in PANELS {
        if !panels.contains(panel) {
            continue;
        }
        for &m in &masses {
            for &r in &loads {
                let p20 = mean_power_20s(k, m, f, r);
                let ps = steady_power(k, m, f, r);
                writeln!(csv, "{k:?},{m:?},{f:?},{r:?},{p20:?},{ps:?}").expect("write to a String");
                n += 1;
            }
        }
    }
    let elapsed = start.elapsed();
    if let Some(dir) = std::path::Path::new(&out).parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    }
    std::fs::write(&out, csv).unwrap_or_else(|e| panic!("{out}: {e}"));
    println!(
        "{n} grid points ({} simulations) in {:.3} s on the physics core; wrote {out}",
        2 * n,
        elapsed.as_secs_f64()
    );
}
