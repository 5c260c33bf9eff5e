//! The full car's ride model (7 degrees of freedom): a rigid body in heave,
//! pitch and roll on four struts, four unsprung masses on their tyres, each
//! on its own road (two tracks, the rear wheels a wheelbase behind the front
//! ones). Small angles, no gravity (motion from static equilibrium), as the
//! quarter car.
//!
//! Coordinates `q = [z, theta, phi, y_fl, y_fr, y_rl, y_rr]`: heave (up),
//! pitch (nose up), roll (left side up), the hubs (up). The body corner above
//! wheel `i` moves by `x_i = e_i . (z, theta, phi)` with `e = (1, a, t_f / 2)`
//! front left, `(1, a, -t_f / 2)` front right, `(1, -b, t_r / 2)` rear left,
//! `(1, -b, -t_r / 2)` rear right; the stroke is `s_i = x_i - y_i = d_i . q`.

use super::harmonic::dynamic_stiffness;
use super::multi_input::{Channel, MultiInput};
use super::quarter_car::Wheel;
use super::road::{Cosine, Road, SplitMix64};
use nalgebra::{Complex, DMatrix};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The corners, in the order of the coordinates and ports.
pub const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// The number of coordinates.
pub const DOF: usize = 7;

/// The sprung body.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Sprung mass, kg.
    pub mass: f64,
    /// Pitch and roll moments of inertia about the centre of gravity, kg m^2.
    pub pitch_inertia: f64,
    pub roll_inertia: f64,
    /// Centre of gravity to front and rear axle, m.
    pub a: f64,
    pub b: f64,
    /// Track widths, m.
    pub track_front: f64,
    pub track_rear: f64,
}

impl Body {
    /// A mid-size saloon: 1200 kg sprung, 2.7 m wheelbase with the centre of
    /// gravity 1.2 m behind the front axle, 1.5 m tracks, and a pitch (roll)
    /// radius of gyration of 1.22 m (0.61 m), `I = m r^2`, the usual ratios
    /// of a passenger car (about 0.45 of the wheelbase, 0.4 of the track).
    pub const TYPICAL: Self = Self {
        mass: 1200.0,
        pitch_inertia: 1800.0,
        roll_inertia: 450.0,
        a: 1.2,
        b: 1.5,
        track_front: 1.5,
        track_rear: 1.5,
    };

    pub fn wheelbase(&self) -> f64 {
        self.a + self.b
    }

    /// `e_i`: how the corner above wheel `i` moves with `(z, theta, phi)`.
    pub fn corner(&self, i: usize) -> [f64; 3] {
        let along = if i < 2 { self.a } else { -self.b };
        let half = 0.5 * if i < 2 { self.track_front } else { self.track_rear };
        [1.0, along, if i.is_multiple_of(2) { half } else { -half }]
    }
}

/// A linear strut element per axle: stiffness, damping and inertance
/// (front for the first two corners, rear for the last two).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Strut {
    pub k: f64,
    pub c: f64,
    /// Inertance (a mass-like term on the stroke acceleration), kg.
    pub b: f64,
}

/// The whole car: body, wheels (front and rear axle), the passive struts
/// inside the model and, for the monolithic reference, harvesters in them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FullCar {
    pub body: Body,
    pub wheel_front: Wheel,
    pub wheel_rear: Wheel,
    pub strut_front: Strut,
    pub strut_rear: Strut,
}

impl FullCar {
    pub fn wheel(&self, i: usize) -> Wheel {
        if i < 2 { self.wheel_front } else { self.wheel_rear }
    }

    pub fn strut(&self, i: usize) -> Strut {
        if i < 2 { self.strut_front } else { self.strut_rear }
    }

    /// `d_i`: the stroke of corner `i` as `d_i . q`.
    pub fn stroke(&self, i: usize) -> [f64; DOF] {
        let e = self.body.corner(i);
        let mut d = [0.0; DOF];
        d[..3].copy_from_slice(&e);
        d[3 + i] = -1.0;
        d
    }

    /// The matrices with the four roads. The strut forces `F_i` (on the hub,
    /// positive up; their reactions on the body corners) are the inputs:
    /// `B_f` column `i` is `-d_i`. Each strut adds `k d d^T`, `c d d^T`,
    /// `b d d^T` to `K`, `C`, `M` (its potential, dissipation and kinetic
    /// energies are `k s^2 / 2`, `c s'^2 / 2`, `b s'^2 / 2`); each tyre `k_t`,
    /// `c_t` on its hub, which the road drives through `k_t r + c_t r'`.
    pub fn system(&self, roads: [Road; 4]) -> MultiInput {
        let body = self.body;
        let mut mass = vec![vec![0.0; DOF]; DOF];
        let mut damping = vec![vec![0.0; DOF]; DOF];
        let mut stiffness = vec![vec![0.0; DOF]; DOF];
        mass[0][0] = body.mass;
        mass[1][1] = body.pitch_inertia;
        mass[2][2] = body.roll_inertia;
        let mut channels = Vec::new();
        let mut forces = Vec::new();
        for (i, road) in roads.into_iter().enumerate() {
            let (w, s, d) = (self.wheel(i), self.strut(i), self.stroke(i));
            mass[3 + i][3 + i] += w.m_u;
            damping[3 + i][3 + i] += w.c_t;
            stiffness[3 + i][3 + i] += w.k_t;
            for r in 0..DOF {
                for c in 0..DOF {
                    mass[r][c] += s.b * d[r] * d[c];
                    damping[r][c] += s.c * d[r] * d[c];
                    stiffness[r][c] += s.k * d[r] * d[c];
                }
            }
            let mut b_r = vec![0.0; DOF];
            let mut b_rd = vec![0.0; DOF];
            b_r[3 + i] = w.k_t;
            b_rd[3 + i] = w.c_t;
            channels.push(Channel { road, b_r, b_rd });
            forces.push(d.iter().map(|x| -x).collect());
        }
        MultiInput {
            mass,
            damping,
            stiffness,
            channels,
            forces,
        }
    }

    /// Mean power dissipated in the damping of strut `i` in the steady state
    /// of `roads` (each cosine's phasor response, summed over the cosines of
    /// distinct pulsations, which average out pairwise): `c <s_i'^2>`. The
    /// cosines of a pulsation shared by several roads are added as phasors
    /// first. NaN at an undamped resonance.
    pub fn steady_strut_power(&self, roads: &[Road; 4], i: usize) -> f64 {
        let system = self.system(roads.clone());
        let m = |rows: &[Vec<f64>]| DMatrix::from_fn(DOF, DOF, |r, c| rows[r][c]);
        let (mass, damping, stiffness) = (m(&system.mass), m(&system.damping), m(&system.stiffness));
        let d = self.stroke(i);
        let mut by_omega: Vec<(f64, Complex<f64>)> = Vec::new();
        for (ch, channel) in system.channels.iter().enumerate() {
            for c in &channel.road.cosines {
                let dynamic = dynamic_stiffness(&mass, &damping, &stiffness, c.omega);
                let mut rhs = nalgebra::DVector::from_element(DOF, Complex::new(0.0, 0.0));
                rhs[3 + ch] = Complex::new(channel.b_r[3 + ch], c.omega * channel.b_rd[3 + ch]);
                let stroke = match dynamic.lu().solve(&rhs) {
                    Some(q) => (0..DOF).map(|k| q[k] * d[k]).sum::<Complex<f64>>(),
                    None => Complex::new(f64::NAN, f64::NAN),
                } * Complex::from_polar(c.amplitude, c.phase);
                match by_omega.iter_mut().find(|(w, _)| *w == c.omega) {
                    Some((_, z)) => *z += stroke,
                    None => by_omega.push((c.omega, stroke)),
                }
            }
        }
        let c = self.strut(i).c;
        by_omega.iter().map(|(w, z)| 0.5 * c * (w * z.norm()).powi(2)).sum()
    }
}

/// Which tracks a bump or a sine road is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Sides {
    Both,
    Left,
    Right,
}

/// How the right track of an ISO 8608 road relates to the left one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Tracks {
    /// Independent realisations (coherence 0).
    Independent,
    /// The coherency (normalised cross-spectral density, real) of the two
    /// tracks falls with the spatial frequency `n` over the track width
    /// `t`: `rho(n) = exp(-decay n t)`; `decay = 0` is two identical tracks.
    Coherent { decay: f64, track: f64 },
}

/// `sin(x) / x`.
fn sinc(x: f64) -> f64 {
    if x == 0.0 { 1.0 } else { x.sin() / x }
}

/// The half-width `D` in `[0, pi]` of the uniform phase difference with
/// `E[cos(delta)] = sinc(D) = rho` (sinc falls monotonically over `[0, pi]`),
/// by bisection to the last bit.
fn phase_spread(rho: f64) -> f64 {
    let rho = rho.clamp(0.0, 1.0);
    let (mut lo, mut hi) = (0.0, PI);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if sinc(mid) > rho { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// The right track of the ISO 8608 road `left`: the same cosines (the same
/// frequencies and amplitudes, so the same PSD realised exactly), each phase
/// shifted by a random `delta` uniform over `[-D, D]`, with `sinc(D) = rho(n)`
/// so that the ensemble coherency of the two tracks is `rho(n)`
/// (`E[cos(delta)] = sinc(D)`, `E[sin(delta)] = 0`). Independent tracks take
/// `D = pi`. The draws come from SplitMix64 seeded with `seed`'s own stream.
pub fn right_track(left: &Road, tracks: Tracks, speed: f64, seed: u64) -> Road {
    let mut random = SplitMix64(seed ^ 0x5851_f42d_4c95_7f2d);
    let cosines = left
        .cosines
        .iter()
        .map(|c| {
            let spread = match tracks {
                Tracks::Independent => PI,
                Tracks::Coherent { decay, track } => {
                    let n = c.omega / (2.0 * PI * speed);
                    phase_spread((-decay * n * track).exp())
                }
            };
            let delta = spread * (2.0 * random.next_unit() - 1.0);
            Cosine {
                phase: c.phase + delta,
                ..*c
            }
        })
        .collect();
    Road { cosines }
}

/// `road` seen `delay` s later.
pub fn delayed(road: &Road, delay: f64) -> Road {
    Road {
        cosines: road
            .cosines
            .iter()
            .map(|c| Cosine {
                phase: c.phase - c.omega * delay,
                start: c.start + delay,
                end: c.end + delay,
                ..*c
            })
            .collect(),
    }
}

/// The four wheels' roads `[fl, fr, rl, rr]` from the left and right tracks
/// (as seen by the front axle), the rear axle seeing them a wheelbase later.
pub fn wheel_roads(left: &Road, right: &Road, wheelbase: f64, speed: f64) -> [Road; 4] {
    let delay = wheelbase / speed;
    [left.clone(), right.clone(), delayed(left, delay), delayed(right, delay)]
}

/// A road on the chosen `sides` only: `(left, right)`.
pub fn on_sides(road: Road, sides: Sides) -> (Road, Road) {
    match sides {
        Sides::Both => (road.clone(), road),
        Sides::Left => (road, Road::flat()),
        Sides::Right => (Road::flat(), road),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multi_input::{LinearForce, MultiInputSystem};

    fn car() -> FullCar {
        let strut = Strut {
            k: 2e4,
            c: 1500.0,
            b: 0.0,
        };
        FullCar {
            body: Body::TYPICAL,
            wheel_front: Wheel::TYPICAL,
            wheel_rear: Wheel::TYPICAL,
            strut_front: strut,
            strut_rear: strut,
        }
    }

    #[test]
    fn corners_follow_the_body() {
        // A pure pitch of 0.01 rad lifts the front corners by a theta and
        // lowers the rear by b theta; a roll lifts the left by t/2 phi.
        let body = Body::TYPICAL;
        let pitch = |i: usize| body.corner(i)[1] * 0.01;
        assert_eq!([pitch(0), pitch(1), pitch(2), pitch(3)], [0.012, 0.012, -0.015, -0.015]);
        let roll = |i: usize| body.corner(i)[2];
        assert_eq!([roll(0), roll(1), roll(2), roll(3)], [0.75, -0.75, 0.75, -0.75]);
    }

    #[test]
    fn a_car_of_dynamic_index_one_on_equal_tracks_is_four_quarter_cars() {
        // Both tracks equal: no roll. With the pitch inertia m a b (dynamic
        // index 1) the front and rear corners decouple (a force at one axle
        // does not move the other), and each corner is a quarter car of
        // body mass m b / (2 L) at the front, m a / (2 L) at the rear.
        let mut c = car();
        c.body.pitch_inertia = c.body.mass * c.body.a * c.body.b;
        let speed = 10.0;
        let (left, right) = on_sides(Road::bump(0.05, 2.0, 3.0, speed), Sides::Both);
        let roads = wheel_roads(&left, &right, c.body.wheelbase(), speed);
        let mut full = MultiInputSystem::new(&c.system(roads.clone()));
        let quarter = |body: f64, road: &Road| {
            MultiInputSystem::new(&MultiInput {
                mass: vec![vec![body, 0.0], vec![0.0, 40.0]],
                damping: vec![vec![1500.0, -1500.0], vec![-1500.0, 1500.0]],
                stiffness: vec![vec![2e4, -2e4], vec![-2e4, 2.2e5]],
                channels: vec![Channel {
                    road: road.clone(),
                    b_r: vec![0.0, 2e5],
                    b_rd: vec![0.0, 0.0],
                }],
                forces: vec![vec![-1.0, 1.0]],
            })
        };
        let l = c.body.wheelbase();
        let mut front = quarter(c.body.mass * c.body.b / (2.0 * l), &roads[0]);
        let mut rear = quarter(c.body.mass * c.body.a / (2.0 * l), &roads[2]);
        let (mut x, mut yf, mut yr) = ([0.0; 14], [0.0; 4], [0.0; 4]);
        let zero = LinearForce::default();
        let mut err: f64 = 0.0;
        for i in 0..1500 {
            let t = i as f64 * 1e-3;
            full.step_slice(&mut x, t, 1e-3, &[zero; 4]);
            front.step_slice(&mut yf, t, 1e-3, &[zero]);
            rear.step_slice(&mut yr, t, 1e-3, &[zero]);
            let corner = |i: usize| {
                let e = c.body.corner(i);
                e[0] * x[0] + e[1] * x[1] + e[2] * x[2]
            };
            for (i, y) in [(0, &yf), (1, &yf), (2, &yr), (3, &yr)] {
                err = err.max((corner(i) - y[0]).abs()).max((x[3 + i] - y[1]).abs());
            }
            err = err.max(x[2].abs());
        }
        // Exact on both sides: rounding only, on a response of ~5e-2 m.
        assert!(err < 1e-14, "{err:e}");
    }

    #[test]
    fn the_rear_wheels_see_the_front_road_a_wheelbase_later() {
        let speed = 15.0;
        let (left, right) = on_sides(Road::bump(0.05, 2.0, 4.0, speed), Sides::Right);
        let roads = wheel_roads(&left, &right, 2.7, speed);
        let delay = 2.7 / speed;
        for t in [0.1, 0.3, 0.35, 0.5] {
            assert_eq!(roads[1].at(t).0, roads[1].at(t).0);
            let (front, rear) = (roads[1].at(t), roads[3].at(t + delay));
            assert!((front.0 - rear.0).abs() < 1e-15 && (front.1 - rear.1).abs() < 1e-13);
            assert_eq!(roads[0].at(t), (0.0, 0.0));
        }
        assert_eq!(
            roads[3].edges(0.0, 10.0),
            vec![4.0 / speed + delay, 6.0 / speed + delay]
        );
    }

    #[test]
    fn right_track_coherency_and_psd() {
        // The same amplitudes (so the same PSD, realised exactly), and the
        // sample coherency sum(a^2 cos(delta)) / sum(a^2) over a band of
        // spatial frequencies near rho(n) within sampling noise: with ~N
        // cosines in the band and |cos(delta)| <= 1, the noise is below
        // 1.5 / sqrt(N) (three standard deviations).
        let speed = 20.0;
        let left = Road::iso8608(3, speed, 11, 0.011, 2.83, 20000);
        for tracks in [
            Tracks::Independent,
            Tracks::Coherent { decay: 2.0, track: 1.5 },
            Tracks::Coherent { decay: 0.0, track: 1.5 },
        ] {
            let right = right_track(&left, tracks, speed, 11);
            assert!(
                left.cosines
                    .iter()
                    .zip(&right.cosines)
                    .all(|(l, r)| l.amplitude == r.amplitude && l.omega == r.omega)
            );
            for (n_lo, n_hi) in [(0.011, 0.1), (0.2, 0.4), (1.0, 2.83)] {
                let band: Vec<_> = left
                    .cosines
                    .iter()
                    .zip(&right.cosines)
                    .filter(|(l, _)| {
                        let n = l.omega / (2.0 * PI * speed);
                        n >= n_lo && n < n_hi
                    })
                    .collect();
                let (mut num, mut den, mut expected) = (0.0, 0.0, 0.0);
                for (l, r) in &band {
                    let n = l.omega / (2.0 * PI * speed);
                    let rho = match tracks {
                        Tracks::Independent => 0.0,
                        Tracks::Coherent { decay, track } => (-decay * n * track).exp(),
                    };
                    // Equal weights: the coherency per cosine, averaged.
                    num += (r.phase - l.phase).cos();
                    den += 1.0;
                    expected += rho;
                }
                let (sample, expected) = (num / den, expected / den);
                let bound = 1.5 / den.sqrt();
                assert!(
                    (sample - expected).abs() < bound,
                    "{tracks:?} {n_lo}..{n_hi}: {sample} vs {expected} (+-{bound})"
                );
            }
        }
        assert!(phase_spread(1.0) < 1e-15 && phase_spread(0.0) == PI);
        assert!((sinc(phase_spread(0.3)) - 0.3).abs() < 1e-15);
    }

    #[test]
    fn steady_strut_power_matches_the_time_average_of_the_exact_stepper() {
        // A sine on the left track: the mean of c s'^2 over many periods in
        // the steady state (after the transient has decayed by e^-30) equals
        // the phasor sum: both from the same matrices, but one by the
        // frequency response, the other by stepping in time.
        let c = car();
        let speed = 10.0;
        let (left, right) = on_sides(Road::sine(0.01, 5.0, speed), Sides::Left);
        let roads = wheel_roads(&left, &right, c.body.wheelbase(), speed);
        let power = c.steady_strut_power(&roads, 0);
        let mut system = MultiInputSystem::new(&c.system(roads));
        let mut x = [0.0; 14];
        let zero = [LinearForce::default(); 4];
        let d = c.stroke(0);
        let h = 1e-3;
        // The period is 0.5 s; settle for 40 s, average over 20 periods.
        for i in 0..40_000 {
            system.step_slice(&mut x, i as f64 * h, h, &zero);
        }
        let (mut sum, steps) = (0.0, 10_000);
        let rate = |x: &[f64; 14]| (0..DOF).map(|k| d[k] * x[DOF + k]).sum::<f64>();
        let mut previous = rate(&x);
        for i in 0..steps {
            system.step_slice(&mut x, 40.0 + i as f64 * h, h, &zero);
            let now = rate(&x);
            // The trapezoid rule over whole periods of a trigonometric
            // polynomial of degree 2 at 500 points a period is exact.
            sum += 0.5 * (previous * previous + now * now) * h;
            previous = now;
        }
        let mean = c.strut(0).c * sum / (steps as f64 * h);
        assert!((mean / power - 1.0).abs() < 1e-9, "{mean} vs {power}");
    }
}
