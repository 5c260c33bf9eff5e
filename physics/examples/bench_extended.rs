//! Speed of the extended stepper against the linear one, on the physics alone:
//!
//! ```text
//! cargo run --release -p ehsa_physics --example bench_extended [case]
//! ```
//!
//! A 20-s run from rest at 1-ms steps, run in turn with the same run of the
//! linear stepper (the paper's model, what the FMU runs with every extension
//! off) 15 times, the best of each and the median ratio of the pairs: the
//! extended stepper with everything off, each extension alone, the realistic
//! study's stops and battery, every extension with the study's stroke and
//! with a 1.5-mm one, and the power-flow efficiency
//! model alone, behind the battery and with all; with
//! an argument, the cases whose names contain it only (for a profiler:
//! `valgrind --tool=callgrind` counts instructions, steadier than the time on
//! a shared machine). The issue asks for at most 5x the linear model with the
//! extensions on; docs/model-notes.md (Sect. 9) has the numbers and what is
//! left above it.

use ehsa_physics::extended::{ExtendedHarvester, Extensions};
use ehsa_physics::{Harvester, Inputs, Params};
use std::hint::black_box;
use std::time::Instant;

const ROUNDS: usize = 15;

/// The best seconds of `a` and of `b`, run in turn [`ROUNDS`] times (after
/// one warm-up each: the machine's speed drifts within seconds, and a ratio
/// of runs taken apart would show the drift), and the median ratio of a run
/// of `b` to the run of `a` just before it.
fn interleaved(mut a: impl FnMut(), mut b: impl FnMut()) -> (f64, f64, f64) {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        f();
        start.elapsed().as_secs_f64()
    };
    time(&mut a);
    time(&mut b);
    let pairs: Vec<(f64, f64)> = (0..ROUNDS).map(|_| (time(&mut a), time(&mut b))).collect();
    let best = |t: fn(&(f64, f64)) -> f64| pairs.iter().map(t).fold(f64::INFINITY, f64::min);
    let mut ratios: Vec<f64> = pairs.iter().map(|(ta, tb)| tb / ta).collect();
    ratios.sort_by(f64::total_cmp);
    (best(|p| p.0), best(|p| p.1), ratios[ROUNDS / 2])
}

fn main() {
    let r_load = Inputs::PAPER.r_load;
    let linear = || {
        let mut h = Harvester::new(Params::PAPER, Inputs::PAPER, 0.0);
        for _ in 0..20_000 {
            h.step(1e-3);
        }
        black_box(h.z);
    };
    let off = Extensions::OFF;
    // Every extension but the power flow, with the study's stops.
    let all_50 = Extensions {
        f_c: 300.0,
        f_s: 400.0,
        c_v: 50.0,
        stroke_max: 0.05,
        k_stop: 1e6,
        c_stop: 2000.0,
        load_type: 2,
        l_coil: 0.01,
        ..off
    };
    let cases = [
        ("extended, all off", off),
        ("viscous c_v = 50", Extensions { c_v: 50.0, ..off }),
        (
            "friction 300/400 N",
            Extensions {
                f_c: 300.0,
                f_s: 400.0,
                ..off
            },
        ),
        (
            "stops +-50 mm",
            Extensions {
                stroke_max: 0.05,
                k_stop: 1e6,
                c_stop: 500.0,
                ..off
            },
        ),
        ("12 V battery", Extensions { load_type: 2, ..off }),
        (
            "coil 0.01 H, battery",
            Extensions {
                l_coil: 0.01,
                load_type: 2,
                ..off
            },
        ),
        (
            // R / L = 5e4 / s: too stiff for a few Taylor expansions.
            "coil 0.01 H, bridge",
            Extensions {
                l_coil: 0.01,
                load_type: 1,
                ..off
            },
        ),
        (
            // The realistic study's stops and battery
            // (python/ehsa_fmu/study/realistic.py: BATTERY).
            "study: stops, battery",
            Extensions {
                stroke_max: 0.05,
                k_stop: 1e6,
                c_stop: 2000.0,
                load_type: 2,
                ..off
            },
        ),
        ("all, +-50 mm stroke", all_50),
        (
            // Stops at +-1.5 mm, which the rod reaches at every reversal: a
            // switch every 10 ms, stick, slip, stops and bridge in turn.
            "all together",
            Extensions {
                f_c: 300.0,
                f_s: 400.0,
                c_v: 50.0,
                stroke_max: 0.0015,
                k_stop: 1e6,
                c_stop: 500.0,
                load_type: 2,
                l_coil: 0.01,
                ..off
            },
        ),
        (
            "power flow",
            Extensions {
                efficiency_model: 1,
                ..off
            },
        ),
        (
            "power flow, battery",
            Extensions {
                efficiency_model: 1,
                load_type: 2,
                ..off
            },
        ),
        (
            // Every extension with the study's stops: what a user turning
            // them all on would run.
            "all with power flow, +-50 mm",
            Extensions {
                efficiency_model: 1,
                ..all_50
            },
        ),
        (
            "all with power flow",
            Extensions {
                efficiency_model: 1,
                f_c: 300.0,
                f_s: 400.0,
                c_v: 50.0,
                stroke_max: 0.0005,
                k_stop: 1e6,
                c_stop: 500.0,
                load_type: 2,
                l_coil: 0.01,
                ..off
            },
        ),
    ];
    // An argument runs the cases whose names contain it only (for a profiler).
    let only = std::env::args().nth(1).unwrap_or_default();
    for (name, ext) in cases.into_iter().filter(|(name, _)| name.contains(only.as_str())) {
        let mut switches = 0;
        let (linear, best, ratio) = interleaved(linear, || {
            let mut h = ExtendedHarvester::new(Params::PAPER, ext, r_load, 0.0);
            for _ in 0..20_000 {
                h.step(1e-3);
            }
            switches = h.switches;
            black_box(h.z);
        });
        println!(
            "{name:<22} best {:>7.3} ms  {ratio:>5.1}x linear (best {:.3} ms)  {switches} switches",
            best * 1e3,
            linear * 1e3
        );
    }
}
