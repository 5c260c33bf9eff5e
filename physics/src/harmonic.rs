//! Exact stepping of a linear mechanical system `M q'' + C q' + K q =
//! b_r r + b_rd r' + b_f F(t)` driven by a [`Road`] (windowed cosines) and a
//! force that is linear over each step. The response is the sum of each
//! cosine's particular solution, the force's, and a homogeneous part carried
//! by `exp(A h)`: exact at any step, with the window edges as breakpoints.
//!
//! A cosine at (or numerically at) a resonance of the system has no usable
//! particular solution: its excitation `a (cos(w t + phi), sin(w t + phi))` is
//! carried instead as two extra states rotated by `W = [0 -w; w 0]`, and the
//! system is stepped with the exponential of the augmented matrix
//! `[A G; 0 W]`, whose Jordan structure gives the secular `t sin(w t)` growth
//! exactly. Cosines of the same pulsation share one such pair.
//!
//! The immutable part (matrices, modes, edges) sits behind an [`Arc`], so that
//! a clone is cheap; the mutable workspace of [`HarmonicSystem::step`] is
//! allocated on the first step and reused, so that stepping allocates nothing
//! after that.

use super::road::Road;
use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// A cosine is resonant when the dynamic stiffness `D(w) = K - w^2 M + i w C`
/// is nearly singular on the scale of the terms that cancel in it:
/// `sigma_min(D) < RESONANT (|K| + w^2 |M| + w |C|)` (Frobenius norms), i.e.
/// within ~0.1 % of an undamped (or very lightly damped) resonance. Not
/// `sigma_min / sigma_max` of `D`: a single coordinate's `D` is perfectly
/// conditioned at any distance from its resonance.
///
/// Why 1e-3: forming `D` costs `eps` of that scale, so the particular
/// amplitude `~ |rhs| / sigma_min` carries an error `~ eps / ratio` of the
/// static response, and the particular method subtracts it from the state and
/// adds it back at every step: at a ratio of 1.25e-6 the tests measure 1.6e-9
/// of the response after 10^4 steps of 1 ms, everything at a ratio of 0.
/// The augmented method is exact at any pulsation but adds two states to the
/// exponential per distinct pulsation, so it is kept to the cosines close to
/// a resonance: at 1e-3 the particular method's loss is ~1e-12, at rounding
/// level like the augmented method's (both measured at ~4e-12 over 10^4
/// steps), so the answer is continuous across the threshold; and a few of
/// the hundreds of cosines of a random road at most fall inside it.
pub const RESONANT: f64 = 1e-3;

/// One non-resonant road cosine's particular response.
#[derive(Clone, Debug)]
struct Mode {
    omega: f64,
    start: f64,
    end: f64,
    /// Complex displacement amplitudes: `q_p = Re(q e^(i omega t))`.
    q: Vec<Complex<f64>>,
}

/// A resonant road cosine, carried by the augmented states of `group`.
#[derive(Clone, Copy, Debug)]
struct Resonant {
    group: usize,
    omega: f64,
    amplitude: f64,
    phase: f64,
    start: f64,
    end: f64,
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

/// `c = a b` for square column-major matrices of one size, in place (`c`
/// distinct from `a` and `b`); plain loops, which neither allocate nor call
/// matrixmultiply (which nalgebra uses above 5x5, with a packing buffer).
pub(crate) fn mul_into(c: &mut DMatrix<f64>, a: &DMatrix<f64>, b: &DMatrix<f64>) {
    let n = a.nrows();
    let (a, b) = (a.as_slice(), b.as_slice());
    let c = c.as_mut_slice();
    c.fill(0.0);
    for j in 0..n {
        for k in 0..n {
            let bkj = b[k + j * n];
            for i in 0..n {
                c[i + j * n] += a[i + k * n] * bkj;
            }
        }
    }
}

/// Scaling and squaring stops when `||a t / 2^s||_1 <= THETA`; the Taylor
/// polynomial of degree `ORDER` then has a relative backward error below
/// `THETA^ORDER / (ORDER + 1)! ~ 4e-22`, far below rounding.
const THETA: f64 = 0.5;
const ORDER: usize = 18;

/// `exp(a t)` into `out` (`w1`, `w2`: workspace of the same size), by scaling
/// and squaring of a Taylor polynomial, without allocating; or NaN where the
/// exponent is not finite or too large for scaling and squaring: the caller's
/// state check then refuses the step.
pub(crate) fn exp_into(a: &DMatrix<f64>, t: f64, out: &mut DMatrix<f64>, w1: &mut DMatrix<f64>, w2: &mut DMatrix<f64>) {
    let n = a.nrows();
    w1.copy_from(a);
    *w1 *= t;
    let norm = w1.iter().map(|x| x.abs()).fold(0.0, f64::max) * n as f64;
    if !(norm.is_finite() && norm < 1e50) {
        out.fill(f64::NAN);
        return;
    }
    let norm1 = w1
        .column_iter()
        .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let squarings = if norm1 > THETA {
        (norm1 / THETA).log2().ceil().max(0.0) as i32
    } else {
        0
    };
    *w1 *= 2f64.powi(-squarings);
    // Horner: P = I + X/1 (I + X/2 (... (I + X/ORDER))).
    out.fill_with_identity();
    for k in (1..=ORDER).rev() {
        mul_into(w2, w1, out);
        *w2 /= k as f64;
        for i in 0..n {
            w2[(i, i)] += 1.0;
        }
        std::mem::swap(out, w2);
    }
    for _ in 0..squarings {
        mul_into(w2, out, out);
        std::mem::swap(out, w2);
    }
}

/// A force `f0 + f1 (t - t0)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearForce {
    pub f0: f64,
    pub f1: f64,
    pub t0: f64,
}

/// What is derived from the matrices and the road once: shared by clones.
#[derive(Debug)]
struct Derived {
    n: usize,
    mass: DMatrix<f64>,
    mass_inv: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    b_r: DVector<f64>,
    b_rd: DVector<f64>,
    b_f: DVector<f64>,
    /// `K^-1 b_f` and `K^-1`: the force's particular solution.
    stiffness_inv: DMatrix<f64>,
    unit_force: DVector<f64>,
    /// `[A G; 0 W]` of size `2 n + 2 groups` (`A` alone without resonances).
    augmented: DMatrix<f64>,
    road: Road,
    modes: Vec<Mode>,
    resonant: Vec<Resonant>,
    /// The finite window edges of the road, sorted, without repeats.
    edges: Vec<f64>,
}

/// Buffers of `step`, sized on its first call; a clone starts empty.
#[derive(Debug, Default)]
struct Workspace {
    /// The step `h` whose `exp` is in `phi`.
    cached: Option<f64>,
    phi: DMatrix<f64>,
    sub: DMatrix<f64>,
    w1: DMatrix<f64>,
    w2: DMatrix<f64>,
    /// `[x - x_p; s]` at the start of a sub-interval.
    z: Vec<f64>,
    /// A particular solution `(q, q')`.
    xp: Vec<f64>,
    /// The force's particular solution `alpha + beta (t - t0)`, and scratch.
    alpha: Vec<f64>,
    beta: Vec<f64>,
    scratch: Vec<f64>,
}

impl Clone for Workspace {
    fn clone(&self) -> Self {
        Self::default()
    }
}

impl Workspace {
    fn ensure(&mut self, n: usize, size: usize) {
        if self.phi.nrows() != size || self.xp.len() != 2 * n {
            let square = || DMatrix::zeros(size, size);
            *self = Self {
                cached: None,
                phi: square(),
                sub: square(),
                w1: square(),
                w2: square(),
                z: vec![0.0; size],
                xp: vec![0.0; 2 * n],
                alpha: vec![0.0; n],
                beta: vec![0.0; n],
                scratch: vec![0.0; n],
            };
        }
    }
}

/// A linear system driven by a road and a force, stepped exactly. Cloning
/// shares the derived modes and matrices (an `Arc`); the clone's workspace is
/// rebuilt on its first step.
#[derive(Clone, Debug)]
pub struct HarmonicSystem {
    derived: Arc<Derived>,
    work: Workspace,
}

/// `K - w^2 M + i w C`.
pub(crate) fn dynamic_stiffness(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    omega: f64,
) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(mass.nrows(), mass.ncols(), |i, j| {
        Complex::new(
            stiffness[(i, j)] - omega * omega * mass[(i, j)],
            omega * damping[(i, j)],
        )
    })
}

impl Derived {
    /// Complex displacement amplitudes for the road `e^(i omega t)`, or None
    /// where the dynamic stiffness is singular.
    fn unit_road_response(&self, omega: f64) -> Option<Vec<Complex<f64>>> {
        let dynamic = dynamic_stiffness(&self.mass, &self.damping, &self.stiffness, omega);
        let rhs = self.b_r.map(|v| Complex::new(v, 0.0)) + self.b_rd.map(|v| Complex::new(0.0, omega * v));
        let q = dynamic.lu().solve(&rhs)?;
        Some(q.iter().copied().collect())
    }

    /// Whether a cosine at `omega` is to be carried by augmented states: see
    /// [`RESONANT`]. Non-finite dynamic stiffnesses are not (their NaN
    /// particular poisons the state, which the caller's check refuses).
    fn is_resonant(&self, omega: f64) -> bool {
        let dynamic = dynamic_stiffness(&self.mass, &self.damping, &self.stiffness, omega);
        if !dynamic.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
            return false;
        }
        let scale = self.stiffness.norm() + omega * omega * self.mass.norm() + omega.abs() * self.damping.norm();
        match dynamic.try_svd(false, false, f64::EPSILON, 1000) {
            Some(svd) => !(svd.singular_values.min() >= RESONANT * scale && scale > 0.0),
            None => true,
        }
    }

    /// The smallest window edge in `(after, before)`.
    fn next_edge(&self, after: f64, before: f64) -> Option<f64> {
        let i = self.edges.partition_point(|&e| e <= after);
        self.edges.get(i).copied().filter(|&e| e < before)
    }

    /// The particular solution `(q, q')` at `t` for the non-resonant cosines
    /// active on the sub-interval around `window_at` and the force `alpha +
    /// beta (t - t0)`, into `x`.
    fn particular(&self, t: f64, window_at: f64, t0: f64, alpha: &[f64], beta: &[f64], x: &mut [f64]) {
        let n = self.n;
        x.fill(0.0);
        for mode in self.modes.iter().filter(|m| m.start <= window_at && window_at < m.end) {
            let e = Complex::from_polar(1.0, mode.omega * t);
            for (i, q) in mode.q.iter().enumerate() {
                let z = q * e;
                x[i] += z.re;
                x[n + i] -= mode.omega * z.im;
            }
        }
        for i in 0..n {
            x[i] += alpha[i] + beta[i] * (t - t0);
            x[n + i] += beta[i];
        }
    }

    /// One sub-interval `[a, b]` without window edges inside.
    fn sub_step(&self, w: &mut Workspace, x: &mut [f64], (a, b): (f64, f64), h: f64, t0: f64) {
        let n2 = 2 * self.n;
        let mid = 0.5 * (a + b);
        let Workspace {
            cached,
            phi,
            sub,
            w1,
            w2,
            z,
            xp,
            alpha,
            beta,
            ..
        } = w;
        self.particular(a, mid, t0, alpha, beta, xp);
        for i in 0..n2 {
            z[i] = x[i] - xp[i];
        }
        z[n2..].fill(0.0);
        for r in self.resonant.iter().filter(|r| r.start <= mid && mid < r.end) {
            let (s, c) = (r.omega * a + r.phase).sin_cos();
            z[n2 + 2 * r.group] += r.amplitude * c;
            z[n2 + 2 * r.group + 1] += r.amplitude * s;
        }
        let propagator: &DMatrix<f64> = if (b - a) == h {
            if *cached != Some(h) {
                exp_into(&self.augmented, h, phi, w1, w2);
                *cached = Some(h);
            }
            phi
        } else {
            exp_into(&self.augmented, b - a, sub, w1, w2);
            sub
        };
        self.particular(b, mid, t0, alpha, beta, xp);
        for (i, xi) in x.iter_mut().enumerate() {
            let mut sum = 0.0;
            for (j, zj) in z.iter().enumerate() {
                sum += propagator[(i, j)] * zj;
            }
            *xi = sum + xp[i];
        }
    }
}

impl HarmonicSystem {
    /// Needs an invertible mass and stiffness. Cosines at or near an undamped
    /// resonance are stepped through augmented states (see the module).
    pub fn new(m: &Matrices, road: Road) -> Self {
        let mass = matrix(&m.mass);
        let damping = matrix(&m.damping);
        let stiffness = matrix(&m.stiffness);
        let n = mass.nrows();
        let mass_inv = mass.clone().try_inverse().expect("invertible mass matrix");
        let stiffness_inv = stiffness.clone().try_inverse().expect("invertible stiffness matrix");
        let b_r = DVector::from_vec(m.road.clone());
        let b_rd = DVector::from_vec(m.road_rate.clone());
        let b_f = DVector::from_vec(m.force.clone());
        let unit_force = &stiffness_inv * &b_f;
        let edges = road.edges(f64::NEG_INFINITY, f64::INFINITY);
        let mut derived = Derived {
            n,
            mass,
            mass_inv,
            damping,
            stiffness,
            b_r,
            b_rd,
            b_f,
            stiffness_inv,
            unit_force,
            augmented: DMatrix::zeros(0, 0),
            road: Road::flat(),
            modes: Vec::new(),
            resonant: Vec::new(),
            edges,
        };
        let mut groups: Vec<f64> = Vec::new();
        for c in &road.cosines {
            // Not resonant: the LU cannot fail but for a NaN, which poisons.
            let response = (!derived.is_resonant(c.omega)).then(|| {
                derived
                    .unit_road_response(c.omega)
                    .unwrap_or_else(|| vec![Complex::new(f64::NAN, f64::NAN); n])
            });
            match response {
                Some(q) => derived.modes.push(Mode {
                    omega: c.omega,
                    start: c.start,
                    end: c.end,
                    q: q.into_iter()
                        .map(|q| q * Complex::from_polar(c.amplitude, c.phase))
                        .collect(),
                }),
                None => {
                    let group = groups.iter().position(|&w| w == c.omega).unwrap_or_else(|| {
                        groups.push(c.omega);
                        groups.len() - 1
                    });
                    derived.resonant.push(Resonant {
                        group,
                        omega: c.omega,
                        amplitude: c.amplitude,
                        phase: c.phase,
                        start: c.start,
                        end: c.end,
                    });
                }
            }
        }
        // x' = A x + G s, s' = W s with s = a (cos, sin)(w t + phi), so that
        // r = s_0 and r' = -w s_1: G = [0; M^-1 b_r, -w M^-1 b_rd].
        let size = 2 * n + 2 * groups.len();
        let mut a = DMatrix::zeros(size, size);
        let d = &derived;
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-&d.mass_inv * &d.stiffness));
        a.view_mut((n, n), (n, n)).copy_from(&(-&d.mass_inv * &d.damping));
        let road_force = &d.mass_inv * &d.b_r;
        let rate_force = &d.mass_inv * &d.b_rd;
        for (g, &w) in groups.iter().enumerate() {
            let k = 2 * n + 2 * g;
            a.view_mut((n, k), (n, 1)).copy_from(&road_force);
            a.view_mut((n, k + 1), (n, 1)).copy_from(&(&rate_force * -w));
            a[(k, k + 1)] = -w;
            a[(k + 1, k)] = w;
        }
        derived.augmented = a;
        derived.road = road;
        Self {
            derived: Arc::new(derived),
            work: Workspace::default(),
        }
    }

    /// Complex displacement amplitudes for the road `e^(i omega t)`. Panics
    /// where the dynamic stiffness is singular (an undamped resonance): see
    /// [`Self::try_unit_road_response`].
    pub fn unit_road_response(&self, omega: f64) -> Vec<Complex<f64>> {
        self.try_unit_road_response(omega)
            .expect("no steady response at an undamped resonance")
    }

    /// Complex displacement amplitudes for the road `e^(i omega t)`, or None
    /// at an undamped resonance.
    pub fn try_unit_road_response(&self, omega: f64) -> Option<Vec<Complex<f64>>> {
        self.derived.unit_road_response(omega)
    }

    pub fn road(&self) -> &Road {
        &self.derived.road
    }

    /// The number `n` of coordinates `q` (the state `[q, q']` has `2 n`).
    pub fn coordinates(&self) -> usize {
        self.derived.n
    }

    /// How many road cosines are carried by augmented states (resonant).
    pub fn resonant_cosines(&self) -> usize {
        self.derived.resonant.len()
    }

    /// Advances the state `x = [q, q']` from `t0` by `h`, exactly.
    pub fn step(&mut self, x: &mut DVector<f64>, t0: f64, h: f64, f: LinearForce) {
        self.step_slice(x.as_mut_slice(), t0, h, f);
    }

    /// [`Self::step`] on a slice `[q, q']` of length `2 n`: allocates nothing
    /// after the first call.
    pub fn step_slice(&mut self, x: &mut [f64], t0: f64, h: f64, f: LinearForce) {
        let d = &*self.derived;
        let n = d.n;
        assert_eq!(x.len(), 2 * n, "a state [q, q'] of length 2 n");
        let w = &mut self.work;
        w.ensure(n, d.augmented.nrows());
        // K beta = b_f f1, K alpha + C beta = b_f f0, q = alpha + beta (t - t0).
        for i in 0..n {
            w.beta[i] = d.unit_force[i] * f.f1;
        }
        for i in 0..n {
            let mut c_beta = 0.0;
            for j in 0..n {
                c_beta += d.damping[(i, j)] * w.beta[j];
            }
            w.scratch[i] = d.b_f[i] * f.f0 - c_beta;
        }
        for i in 0..n {
            let mut sum = 0.0;
            for j in 0..n {
                sum += d.stiffness_inv[(i, j)] * w.scratch[j];
            }
            w.alpha[i] = sum;
        }
        let t1 = t0 + h;
        let mut a = t0;
        loop {
            match d.next_edge(a, t1) {
                Some(edge) => {
                    d.sub_step(w, x, (a, edge), h, f.t0);
                    a = edge;
                }
                None => {
                    d.sub_step(w, x, (a, t1), h, f.t0);
                    break;
                }
            }
        }
    }

    /// `q''` at `t` from the equations of motion.
    pub fn acceleration(&self, x: &DVector<f64>, t: f64, force: f64) -> DVector<f64> {
        let mut out = DVector::zeros(self.derived.n);
        self.acceleration_into(x.as_slice(), t, force, out.as_mut_slice());
        out
    }

    /// [`Self::acceleration`] of a state slice `[q, q']` into `out` (length
    /// `n`), without allocating.
    pub fn acceleration_into(&self, x: &[f64], t: f64, force: f64, out: &mut [f64]) {
        let d = &*self.derived;
        let n = d.n;
        let (r, rd) = d.road.at(t);
        let (q, qd) = x.split_at(n);
        // rhs = -C q' - K q + b_r r + b_rd r' + b_f F, recomputed per row of
        // M^-1 (n is small) so that no buffer is needed.
        let rhs = |k: usize| {
            let (mut c, mut s) = (0.0, 0.0);
            for j in 0..n {
                c += d.damping[(k, j)] * qd[j];
                s += d.stiffness[(k, j)] * q[j];
            }
            -c - s + d.b_r[k] * r + d.b_rd[k] * rd + d.b_f[k] * force
        };
        for (i, o) in out.iter_mut().enumerate() {
            let mut sum = 0.0;
            for k in 0..n {
                sum += d.mass_inv[(i, k)] * rhs(k);
            }
            *o = sum;
        }
    }

    /// Mean power `c_ii <q_i'^2>` of the damper on coordinate `i` in the steady
    /// state, summed over the road's cosines (which average out pairwise); NaN
    /// with a cosine at an undamped resonance, which has no steady state.
    pub fn steady_damper_power(&self, i: usize) -> f64 {
        let d = &*self.derived;
        let c = d.damping[(i, i)];
        let modes: f64 = d
            .modes
            .iter()
            .map(|m| 0.5 * c * (m.omega * m.q[i].norm()).powi(2))
            .sum();
        let resonant: f64 = d
            .resonant
            .iter()
            .map(|r| match d.unit_road_response(r.omega) {
                Some(q) => 0.5 * c * (r.omega * r.amplitude * q[i].norm()).powi(2),
                None => f64::NAN,
            })
            .sum();
        modes + resonant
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

    /// `m y'' + k y = k r` with `m = 1`, `k = 4 pi^2`: the wheel hops at
    /// `w0 = 2 pi` rad/s.
    fn unit_wheel(road: Road) -> HarmonicSystem {
        let k = 4.0 * std::f64::consts::PI * std::f64::consts::PI;
        let one = |x: f64| vec![vec![x]];
        HarmonicSystem::new(
            &Matrices {
                mass: one(1.0),
                damping: one(0.0),
                stiffness: one(k),
                road: vec![k],
                road_rate: vec![0.0],
                force: vec![1.0],
            },
            road,
        )
    }

    /// `(y, y')` of `y'' + w0^2 y = w0^2 a cos(w t + phi)` from rest, in a
    /// form without cancellation near `w = w0`: with `S = (w + w0)/2`, `D =
    /// (w - w0)/2`, `y = a w0^2/(w0 + w) [sin(S t + phi) sin(D t)/D -
    /// sin(phi) sin(w0 t)/w0]`. At `w = w0` (`sin(D t)/D = t`) it is the
    /// secular `y_p = (a w0/2) t sin(w0 t + phi)` plus the homogeneous
    /// `-(a/2) sin(phi) sin(w0 t)` that cancels `y_p'(0) = (a w0/2) sin(phi)`.
    fn from_rest(a: f64, phi: f64, w: f64, w0: f64, t: f64) -> (f64, f64) {
        let (sum, diff) = (0.5 * (w + w0), 0.5 * (w - w0));
        let p = a * w0 * w0 / (w0 + w);
        let sinc = if diff == 0.0 { t } else { (diff * t).sin() / diff };
        let y = p * ((sum * t + phi).sin() * sinc - phi.sin() * (w0 * t).sin() / w0);
        let v = p
            * (sum * (sum * t + phi).cos() * sinc + (sum * t + phi).sin() * (diff * t).cos()
                - phi.sin() * (w0 * t).cos());
        (y, v)
    }

    /// The largest errors of `y` and `y'` against [`from_rest`] over 10 s at
    /// 1 ms, each relative to the largest `|y|`, `|y'|` there; and the states.
    fn against_closed_form(system: &mut HarmonicSystem) -> (f64, f64, Vec<[f64; 2]>) {
        let c = system.road().cosines[0];
        let w0 = (4.0 * std::f64::consts::PI * std::f64::consts::PI).sqrt();
        let mut x = [0.0, 0.0];
        let (mut err, mut max, mut states) = ([0.0f64; 2], [0.0f64; 2], Vec::new());
        for i in 0..10_000 {
            system.step_slice(&mut x, i as f64 * 1e-3, 1e-3, LinearForce::default());
            let (y, v) = from_rest(c.amplitude, c.phase, c.omega, w0, (i + 1) as f64 * 1e-3);
            for (k, exact) in [y, v].into_iter().enumerate() {
                err[k] = err[k].max((x[k] - exact).abs());
                max[k] = max[k].max(exact.abs());
            }
            states.push(x);
        }
        (err[0] / max[0], err[1] / max[1], states)
    }

    #[test]
    fn a_cosine_at_the_undamped_resonance_grows_secularly_and_exactly() {
        // The road cosine's pulsation 2 pi speed / wavelength is the wheel's
        // sqrt(k/m) to the last bit: the dynamic stiffness is exactly 0.
        let mut system = unit_wheel(Road::sine(0.01, 1.0, 1.0));
        assert_eq!(system.resonant_cosines(), 1);
        let (ey, ev, states) = against_closed_form(&mut system);
        assert!(ey < 1e-9 && ev < 1e-9, "relative errors {ey:e} (y), {ev:e} (y')");
        // Secular: |y| near t = 10 s is ~ a w0 t / 2 = 0.1 pi.
        let late = states[9_000..].iter().map(|x| x[0].abs()).fold(0.0, f64::max);
        assert!(
            (late / (0.01 * std::f64::consts::PI * 10.0) - 1.0).abs() < 1e-3,
            "{late}"
        );
        // A few large steps, one of them 5 s, reach the same state.
        let c = system.road().cosines[0];
        let mut x = [0.0, 0.0];
        let mut t = 0.0;
        for h in [0.3, 1.7, 5.0, 3.0] {
            system.step_slice(&mut x, t, h, LinearForce::default());
            t += h;
        }
        let (y, v) = from_rest(c.amplitude, c.phase, c.omega, 2.0 * std::f64::consts::PI, t);
        let scale = 0.01 * std::f64::consts::PI * 10.0;
        assert!((x[0] - y).abs() < 1e-9 * scale, "{} vs {y}", x[0]);
        assert!(
            (x[1] - v).abs() < 1e-9 * scale * 2.0 * std::f64::consts::PI,
            "{} vs {v}",
            x[1]
        );
    }

    #[test]
    fn near_resonance_is_finite_exact_and_continuous_with_resonance() {
        let (_, _, resonant) = against_closed_form(&mut unit_wheel(Road::sine(0.01, 1.0, 1.0)));
        let scale = resonant.iter().map(|x| x[0].abs()).fold(0.0, f64::max);
        // Off by 1e-9, 8e-4 (augmented states) and 1.25e-3 (a particular
        // solution, just past the threshold): each exact to its closed form,
        // and within O(detuning * w0 * t) of the resonant answer.
        for (detuning, resonant_cosines) in [(1e-9, 1), (8e-4, 1), (1.25e-3, 0)] {
            let mut system = unit_wheel(Road::sine(0.01, 1.0 / (1.0 + detuning), 1.0));
            assert_eq!(system.resonant_cosines(), resonant_cosines, "{detuning}");
            let (ey, ev, near) = against_closed_form(&mut system);
            assert!(ey < 1e-9 && ev < 1e-9, "{detuning}: relative errors {ey:e}, {ev:e}");
            let apart = near
                .iter()
                .zip(&resonant)
                .map(|(a, b)| (a[0] - b[0]).abs())
                .fold(0.0, f64::max);
            let bound = detuning * 2.0 * std::f64::consts::PI * 10.0 * scale;
            assert!(apart.is_finite() && apart < bound, "{detuning}: {apart:e} vs {bound:e}");
        }
    }

    #[test]
    fn a_resonant_bump_is_exact_in_its_window_and_after() {
        // A 1 - cos bump of height h, crossed in 1 s (the wheel's period)
        // from t = 0.5 s: inside, y = h/2 (1 - cos(w tau)) - (h w / 4) tau
        // sin(w tau) (the constant's response and the resonant cosine's
        // with a = -h/2, phi = 0); from its end (y = 0, y' = -h w^2 / 4) a
        // free oscillation.
        let (h, w) = (0.1, 2.0 * std::f64::consts::PI);
        let mut system = unit_wheel(Road::bump(h, 1.0, 0.5, 1.0));
        assert_eq!(system.resonant_cosines(), 1);
        let exact = |t: f64| {
            let tau = t - 0.5;
            if tau <= 0.0 {
                (0.0, 0.0)
            } else if tau < 1.0 {
                let (s, c) = (w * tau).sin_cos();
                (
                    0.5 * h * (1.0 - c) - 0.25 * h * w * tau * s,
                    0.5 * h * w * s - 0.25 * h * w * (s + w * tau * c),
                )
            } else {
                let v_end = -0.25 * h * w * w;
                let (s, c) = (w * (tau - 1.0)).sin_cos();
                (v_end / w * s, v_end * c)
            }
        };
        let mut x = [0.0, 0.0];
        let mut err: f64 = 0.0;
        for i in 0..3000 {
            system.step_slice(&mut x, i as f64 * 1e-3 + 0.0003, 1e-3, LinearForce::default());
            let (y, v) = exact((i + 1) as f64 * 1e-3 + 0.0003);
            err = err.max((x[0] - y).abs() / h).max((x[1] - v).abs() / (h * w * w));
        }
        assert!(err < 1e-9, "{err:e}");
        // One step across the whole window.
        let mut x = [0.0, 0.0];
        system.step_slice(&mut x, 0.0, 2.25, LinearForce::default());
        let (y, v) = exact(2.25);
        assert!(
            (x[0] - y).abs() < 1e-12 && (x[1] - v).abs() < 1e-11,
            "{x:?} vs {y}, {v}"
        );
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
