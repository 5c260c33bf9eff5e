//! One case of the extended stepper, for a profiler:
//!
//! ```text
//! cargo build --release -p ehsa_physics --example profile_extended
//! valgrind --tool=callgrind target/release/examples/profile_extended [seconds]
//! ```
//!
//! Every extension on (the bench's "all together"), from rest at 1-ms steps.

use ehsa_physics::extended::{ExtendedHarvester, Extensions};
use ehsa_physics::{Inputs, Params};

fn main() {
    let seconds: f64 = std::env::args().nth(1).map_or(2.0, |s| s.parse().expect("seconds"));
    let ext = Extensions {
        f_c: 300.0,
        f_s: 400.0,
        c_v: 50.0,
        stroke_max: 0.0015,
        k_stop: 1e6,
        c_stop: 500.0,
        load_type: 2,
        l_coil: 0.01,
        ..Extensions::OFF
    };
    let mut h = ExtendedHarvester::new(Params::PAPER, ext, Inputs::PAPER.r_load, 0.0);
    for _ in 0..(seconds * 1e3).round() as usize {
        h.step(1e-3);
    }
    println!("z = {}, {} switches", h.z, h.switches);
}
