//! Exact stepping of a linear mechanical system `M q'' + C q' + K q =
//! b_r r + b_rd r' + b_f F(t)` driven by a [`Road`] (windowed cosines) and a
//! force that is linear over each step. The response is the sum of each
//! cosine's particular solution, the force's, and a homogeneous part carried
//! by `exp(A h)`: exact at any step, with the window edges as breakpoints.

use super::road::Road;
use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// One road cosine's particular response.
#[derive(Clone, Debug)]
struct Mode {
    omega: f64,
    start: f64,
    end: f64,
    /// Complex displacement amplitudes: `q_p = Re(q e^(i omega t))`.
    q: Vec<Complex<f64>>,
}

/// The system's matrices, as given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Matrices {
    pub mass: Vec<Vec<f64>>,
    pub damping: Vec<Vec<f64>>,
    pub stiffness: Vec<Vec<f64>>,
    pub road: Vec<f64>,
    pub road_rate: Vec<f64>,
    pub force: Vec<f64>,
}

fn matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows.len(), |i, j| rows[i][j])
}

/// `exp(a t)`, or NaN where the exponent is not finite or too large for
/// scaling and squaring (nalgebra's would square up to 2^64 times): the
/// caller's state check then refuses the step.
fn exp(a: &DMatrix<f64>, t: f64) -> DMatrix<f64> {
    let scaled = a * t;
    let norm = scaled.iter().map(|x| x.abs()).fold(0.0, f64::max) * scaled.nrows() as f64;
    if norm.is_finite() && norm < 1e50 {
        scaled.exp()
    } else {
        DMatrix::from_element(a.nrows(), a.ncols(), f64::NAN)
    }
}

/// A force `f0 + f1 (t - t0)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearForce {
    pub f0: f64,
    pub f1: f64,
    pub t0: f64,
}

#[derive(Clone, Debug)]
pub struct HarmonicSystem {
    n: usize,
    mass: DMatrix<f64>,
    mass_inv: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    stiffness_inv: DMatrix<f64>,
    b_r: DVector<f64>,
    b_rd: DVector<f64>,
    b_f: DVector<f64>,
    a: DMatrix<f64>,
    road: Road,
    modes: Vec<Mode>,
    cached: Option<(f64, DMatrix<f64>)>,
}

impl HarmonicSystem {
    /// Needs an invertible mass and stiffness, and no cosine of the road at an
    /// undamped resonance.
    pub fn new(m: &Matrices, road: Road) -> Self {
        let mass = matrix(&m.mass);
        let damping = matrix(&m.damping);
        let stiffness = matrix(&m.stiffness);
        let n = mass.nrows();
        let mass_inv = mass.clone().try_inverse().expect("invertible mass matrix");
        let stiffness_inv = stiffness.clone().try_inverse().expect("invertible stiffness matrix");
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-&mass_inv * &stiffness));
        a.view_mut((n, n), (n, n)).copy_from(&(-&mass_inv * &damping));
        let b_r = DVector::from_vec(m.road.clone());
        let b_rd = DVector::from_vec(m.road_rate.clone());
        let b_f = DVector::from_vec(m.force.clone());
        let mut system = Self {
            n,
            mass: mass.clone(),
            mass_inv,
            damping,
            stiffness,
            stiffness_inv,
            b_r,
            b_rd,
            b_f,
            a,
            road: Road::flat(),
            modes: Vec::new(),
            cached: None,
        };
        system.modes = road
            .cosines
            .iter()
            .map(|c| Mode {
                omega: c.omega,
                start: c.start,
                end: c.end,
                q: system
                    .unit_road_response(c.omega)
                    .into_iter()
                    .map(|q| q * Complex::from_polar(c.amplitude, c.phase))
                    .collect(),
            })
            .collect();
        system.road = road;
        system
    }

    /// Complex displacement amplitudes for the road `e^(i omega t)`.
    pub fn unit_road_response(&self, omega: f64) -> Vec<Complex<f64>> {
        let complex = |x: &DMatrix<f64>| x.map(|v| Complex::new(v, 0.0));
        let dynamic = complex(&self.stiffness) - complex(&self.mass) * Complex::new(omega * omega, 0.0)
            + complex(&self.damping) * Complex::new(0.0, omega);
        let rhs = self.b_r.map(|v| Complex::new(v, 0.0)) + self.b_rd.map(|v| Complex::new(0.0, omega * v));
        let q = dynamic
            .lu()
            .solve(&rhs)
            .expect("no road cosine at an undamped resonance");
        q.iter().copied().collect()
    }

    pub fn road(&self) -> &Road {
        &self.road
    }

    /// The particular solution `(q, q')` at `t` for the cosines active on the
    /// sub-interval around `window_at` and the force `f`.
    fn particular(&self, t: f64, window_at: f64, f: LinearForce) -> DVector<f64> {
        let mut x = DVector::zeros(2 * self.n);
        for mode in self.modes.iter().filter(|m| m.start <= window_at && window_at < m.end) {
            let e = Complex::from_polar(1.0, mode.omega * t);
            for (i, q) in mode.q.iter().enumerate() {
                let z = q * e;
                x[i] += z.re;
                x[self.n + i] -= mode.omega * z.im;
            }
        }
        // K beta = b_f f1, K alpha + C beta = b_f f0, q = alpha + beta (t - t0).
        let beta = &self.stiffness_inv * &self.b_f * f.f1;
        let alpha = &self.stiffness_inv * (&self.b_f * f.f0 - &self.damping * &beta);
        let q = alpha + &beta * (t - f.t0);
        for i in 0..self.n {
            x[i] += q[i];
            x[self.n + i] += beta[i];
        }
        x
    }

    fn propagator(&mut self, dt: f64) -> DMatrix<f64> {
        match &self.cached {
            Some((h, phi)) if *h == dt => phi.clone(),
            _ => {
                let phi = exp(&self.a, dt);
                self.cached = Some((dt, phi.clone()));
                phi
            }
        }
    }

    /// Advances the state `x = [q, q']` from `t0` by `h`, exactly.
    pub fn step(&mut self, x: &mut DVector<f64>, t0: f64, h: f64, f: LinearForce) {
        let t1 = t0 + h;
        let mut points = vec![t0];
        points.extend(self.road.edges(t0, t1));
        points.push(t1);
        for pair in points.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let mid = 0.5 * (a + b);
            let deviation = &*x - self.particular(a, mid, f);
            let phi = if (b - a) == h {
                self.propagator(h)
            } else {
                (&self.a * (b - a)).exp()
            };
            *x = phi * deviation + self.particular(b, mid, f);
        }
    }

    /// `q''` at `t` from the equations of motion.
    pub fn acceleration(&self, x: &DVector<f64>, t: f64, force: f64) -> DVector<f64> {
        let n = self.n;
        let (r, rd) = self.road.at(t);
        let q = x.rows(0, n);
        let qd = x.rows(n, n);
        let rhs = -&self.damping * qd - &self.stiffness * q + &self.b_r * r + &self.b_rd * rd + &self.b_f * force;
        &self.mass_inv * rhs
    }

    /// Mean power `c_ii <q_i'^2>` of the damper on coordinate `i` in the steady
    /// state, summed over the road's cosines (which average out pairwise).
    pub fn steady_damper_power(&self, i: usize) -> f64 {
        let c = self.damping[(i, i)];
        self.modes
            .iter()
            .map(|m| 0.5 * c * (m.omega * m.q[i].norm()).powi(2))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn oscillator(road: Road) -> HarmonicSystem {
        let one = |x: f64| vec![vec![x]];
        HarmonicSystem::new(
            &Matrices {
                mass: one(40.0),
                damping: one(300.0),
                stiffness: one(2e5),
                road: vec![2e5],
                road_rate: vec![300.0],
                force: vec![1.0],
            },
            road,
        )
    }

    #[test]
    fn satisfies_the_equation_of_motion_and_steps_consistently() {
        // One long step and many short ones reach the same state, and the
        // residual of the ODE by central differences is at rounding level.
        let road = Road::bump(0.05, 1.0, 1.0, 10.0);
        let force = LinearForce {
            f0: 100.0,
            f1: -50.0,
            t0: 0.0,
        };
        let mut long = oscillator(road.clone());
        let mut x_long = DVector::from_vec(vec![0.0, 0.0]);
        long.step(&mut x_long, 0.0, 0.37, force);
        let mut short = oscillator(road);
        let mut x = DVector::from_vec(vec![0.0, 0.0]);
        for i in 0..370 {
            short.step(&mut x, i as f64 * 1e-3, 1e-3, force);
        }
        assert!((&x - &x_long).norm() < 1e-12 * x_long.norm(), "{x} vs {x_long}");
        // z'' from the ODE against a difference of velocities over +-1 us.
        let t = 0.37;
        let mut plus = x_long.clone();
        long.step(&mut plus, t, 1e-6, force);
        let mut minus = DVector::from_vec(vec![0.0, 0.0]);
        long.step(&mut minus, 0.0, t - 1e-6, force);
        let fd = (plus[1] - minus[1]) / 2e-6;
        let exact = long.acceleration(&x_long, t, 100.0 - 50.0 * t)[0];
        // The difference quotient is good to ~ (w dt)^2 with w ~ 70 rad/s.
        assert!((fd - exact).abs() < 1e-6 * exact.abs().max(1.0), "{fd} vs {exact}");
    }
}
