//! No heap allocation per step of the exact linear stepper: a counting global
//! allocator (in this test binary only) counts the allocations a thread makes
//! while it steps a `HarmonicSystem`, after a warm-up (the first step sizes
//! the workspace). The FMUs' own step paths are counted by the conformance
//! suite.

use ehsa_physics::Params;
use ehsa_physics::harmonic::{HarmonicSystem, LinearForce, Matrices};
use ehsa_physics::quarter_car::{Wheel, quarter_car};
use ehsa_physics::road::Road;
use fmu_conformance::alloc::{Counting, allocations};
use nalgebra::DVector;
use std::f64::consts::PI;

#[global_allocator]
static ALLOCATOR: Counting = Counting;

const SPEED: f64 = 96.0 / 3.6;

/// A 500-cosine ISO 8608 road with a bump 5 m down it (its window edges at
/// 0.19 s and 0.26 s, inside the counted steps).
fn iso_and_bump() -> Road {
    let mut road = Road::iso8608(2, SPEED, 1, 0.011, 2.83, 500);
    road.cosines.extend(Road::bump(0.05, 2.0, 5.0, SPEED).cosines);
    road
}

/// 1000 steps of 1 ms from `t = 1 ms` after one warm-up step, then 1000 of
/// alternating sizes, with the acceleration after each: their allocations.
fn count_steps(system: &mut HarmonicSystem) -> (usize, usize) {
    let n = system.coordinates();
    let mut x = DVector::zeros(2 * n);
    let mut acc = vec![0.0; n];
    let force = LinearForce {
        f0: 100.0,
        f1: -20.0,
        t0: 0.0,
    };
    system.step(&mut x, 0.0, 1e-3, force);
    let fixed = allocations(|| {
        for i in 1..1001 {
            system.step(&mut x, i as f64 * 1e-3, 1e-3, force);
            system.acceleration_into(x.as_slice(), (i + 1) as f64 * 1e-3, 0.0, &mut acc);
            std::hint::black_box(system.road().at((i + 1) as f64 * 1e-3));
        }
    });
    let mut t = 1.001;
    let alternating = allocations(|| {
        for i in 0..1000 {
            let h = if i % 2 == 0 { 1e-3 } else { 2.5e-3 };
            system.step_slice(x.as_mut_slice(), t, h, force);
            t += h;
        }
    });
    assert!(x.iter().all(|v| v.is_finite()), "{x}");
    (fixed, alternating)
}

#[test]
fn the_counter_counts() {
    assert_eq!(allocations(|| drop(std::hint::black_box(vec![1u8; 10]))), 1);
    assert_eq!(allocations(|| {}), 0);
}

#[test]
fn stepping_a_harmonic_system_allocates_nothing() {
    let wheel = HarmonicSystem::new(&Wheel::TYPICAL.matrices(), iso_and_bump());
    let car = HarmonicSystem::new(&quarter_car(&Params::PAPER, 490.0, &Wheel::TYPICAL), iso_and_bump());
    // The unit wheel at an exact resonance with one road cosine: augmented
    // states in the exponential.
    let k = 4.0 * PI * PI;
    let one = |x: f64| vec![vec![x]];
    let mut road = iso_and_bump();
    road.cosines.extend(Road::sine(0.01, 1.0, 1.0).cosines);
    let resonant = HarmonicSystem::new(
        &Matrices {
            mass: one(1.0),
            damping: one(0.0),
            stiffness: one(k),
            road: vec![k],
            road_rate: vec![0.0],
            force: vec![1.0],
        },
        road,
    );
    assert!(resonant.resonant_cosines() >= 1);
    for (name, mut system) in [("wheel", wheel), ("quarter car", car), ("resonant wheel", resonant)] {
        let (fixed, alternating) = count_steps(&mut system);
        assert_eq!(fixed, 0, "{name}: allocations in 1000 steps of 1 ms across the bump");
        assert_eq!(alternating, 0, "{name}: allocations in 1000 steps of alternating sizes");
    }
}

#[test]
fn a_clone_shares_the_modes() {
    let mut system = HarmonicSystem::new(&Wheel::TYPICAL.matrices(), iso_and_bump());
    let mut x = [0.0, 0.0];
    system.step_slice(&mut x, 0.0, 1e-3, LinearForce::default());
    let mut copy = None;
    let n = allocations(|| copy = Some(system.clone()));
    assert_eq!(n, 0, "a clone of a 502-cosine system");
    let mut copy = copy.unwrap();
    let mut y = x;
    // Its workspace is rebuilt on its first step, then it allocates nothing.
    copy.step_slice(&mut y, 1e-3, 1e-3, LinearForce::default());
    system.step_slice(&mut x, 1e-3, 1e-3, LinearForce::default());
    assert_eq!(x, y);
    let n = allocations(|| copy.step_slice(&mut y, 2e-3, 1e-3, LinearForce::default()));
    assert_eq!(n, 0);
}
