//! Exact stepping of a linear mechanical system with several road channels
//! and several forces, `M q'' + C q' + K q = sum_c (b_r,c r_c + b_rd,c r_c') +
//! B_f F(t)`: the multi-input form of [`crate::harmonic`], for the full car
//! (four wheels, each on its own road, four strut forces).
//!
//! As in [`crate::harmonic`], each non-resonant road cosine contributes its
//! particular solution, resonant ones are carried by two extra states
//! rotated by `W = [0 -w; w 0]`, and a homogeneous part is carried by the
//! matrix exponential, with the window edges as breakpoints. Unlike it, the
//! forces (linear over a step) are carried by two extra states each, `(F,
//! F')` with `F'' = 0`, so that no particular solution of the force, and so
//! no `K^-1`, is needed: a vehicle body on no suspension spring (a singular
//! `K`) is stepped exactly too. A constant road term (`w = 0`) on such a
//! system is resonant and carried by states likewise.

use super::harmonic::{RESONANT, dynamic_stiffness, exp_into};
use super::road::Road;
use nalgebra::{Complex, DMatrix, DVector};
use std::collections::HashMap;
use std::sync::Arc;

pub use super::harmonic::LinearForce;

/// One road input: its profile and where it enters the equations.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    pub road: Road,
    pub b_r: Vec<f64>,
    pub b_rd: Vec<f64>,
}

/// The system's matrices and inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiInput {
    pub mass: Vec<Vec<f64>>,
    pub damping: Vec<Vec<f64>>,
    pub stiffness: Vec<Vec<f64>>,
    pub channels: Vec<Channel>,
    /// The columns of `B_f`, one per force.
    pub forces: Vec<Vec<f64>>,
}

/// The non-resonant cosines of one pulsation and window, all channels
/// summed: `q_p = Re(q e^(i omega t))`.
#[derive(Clone, Debug)]
struct Mode {
    omega: f64,
    start: f64,
    end: f64,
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

#[derive(Debug)]
struct Derived {
    n: usize,
    forces: usize,
    mass_inv: DMatrix<f64>,
    damping: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    b_f: DMatrix<f64>,
    channels: Vec<(Road, DVector<f64>, DVector<f64>)>,
    /// `[A B 0; 0 N 0; 0 0 W]`: the state, the forces' `(F, F')` (`N` their
    /// shift), the resonant groups.
    augmented: DMatrix<f64>,
    /// `||augmented||_1`, for the step correction of [`Derived::sub_step`].
    norm1: f64,
    modes: Vec<Mode>,
    resonant: Vec<Resonant>,
    edges: Vec<f64>,
}

/// Buffers of `step`, sized on its first call; a clone starts empty (an
/// empty `Vec` or matrix holds no heap memory, so cloning allocates nothing)
/// but for the kept step, whose exponential it computes again when first
/// needed: so a clone goes on bit for bit as the original does.
#[derive(Debug, Default)]
struct Workspace {
    /// The whole step whose exponential `phi` holds, once `phi_ready`.
    kept: Option<f64>,
    phi_ready: bool,
    phi: DMatrix<f64>,
    sub: DMatrix<f64>,
    w1: DMatrix<f64>,
    w2: DMatrix<f64>,
    z: Vec<f64>,
    xp: Vec<f64>,
    /// `A z` and `A A z`: the correction to a nearly equal cached step.
    az: Vec<f64>,
    aaz: Vec<f64>,
    /// The particular solution at the last sub-step's end, and that end's
    /// time (its bits) and window: the next sub-step's start, most often.
    end: Vec<f64>,
    end_at: Option<(u64, usize)>,
}

impl Clone for Workspace {
    fn clone(&self) -> Self {
        Self {
            kept: self.kept,
            ..Self::default()
        }
    }
}

impl Workspace {
    fn ensure(&mut self, n: usize, size: usize) {
        if self.phi.nrows() != size || self.xp.len() != 2 * n {
            let square = || DMatrix::zeros(size, size);
            *self = Self {
                kept: self.kept,
                phi_ready: false,
                phi: square(),
                sub: square(),
                w1: square(),
                w2: square(),
                z: vec![0.0; size],
                xp: vec![0.0; 2 * n],
                az: vec![0.0; size],
                aaz: vec![0.0; size],
                end: vec![0.0; 2 * n],
                end_at: None,
            };
        }
    }
}

/// A linear system with several roads and forces, stepped exactly. Clones
/// share the derived part (an `Arc`).
#[derive(Clone, Debug)]
pub struct MultiInputSystem {
    derived: Arc<Derived>,
    work: Workspace,
}

/// `out = a x` for the first `out.len()` rows of `a`, without allocating;
/// by columns of the column-major storage (plain slices: fast unoptimised too).
fn mul_vec(a: &DMatrix<f64>, x: &[f64], out: &mut [f64]) {
    let rows = a.nrows();
    out.fill(0.0);
    for (column, xj) in a.as_slice().chunks_exact(rows).zip(x) {
        for (o, aij) in out.iter_mut().zip(column) {
            *o += aij * xj;
        }
    }
}

fn matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows.len(), |i, j| rows[i][j])
}

/// Whether a cosine at `omega` is carried by augmented states: the test of
/// [`crate::harmonic::RESONANT`] (a dynamic stiffness nearly singular on the
/// scale of its terms), where the reasons for the threshold are given.
fn is_resonant(mass: &DMatrix<f64>, damping: &DMatrix<f64>, stiffness: &DMatrix<f64>, omega: f64) -> bool {
    let dynamic = dynamic_stiffness(mass, damping, stiffness, omega);
    if !dynamic.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        return false;
    }
    let scale = stiffness.norm() + omega * omega * mass.norm() + omega.abs() * damping.norm();
    match dynamic.try_svd(false, false, f64::EPSILON, 1000) {
        Some(svd) => !(svd.singular_values.min() >= RESONANT * scale && scale > 0.0),
        None => true,
    }
}

impl Derived {
    fn next_edge(&self, after: f64, before: f64) -> Option<f64> {
        let i = self.edges.partition_point(|&e| e <= after);
        self.edges.get(i).copied().filter(|&e| e < before)
    }

    /// The road modes' particular solution `(q, q')` at `t` for the window
    /// around `window_at`, into `x`.
    fn particular(&self, t: f64, window_at: f64, x: &mut [f64]) {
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
    }

    /// One sub-interval `[a, b]` without window edges inside; `whole` when
    /// it is the whole step `h` (its exponential is cached: `b - a` may
    /// differ from `h` in the last bit, so it is not compared).
    fn sub_step(&self, w: &mut Workspace, x: &mut [f64], (a, b): (f64, f64), h: Option<f64>, forces: &[LinearForce]) {
        let (n2, nf2) = (2 * self.n, 2 * self.forces);
        let mid = 0.5 * (a + b);
        let Workspace {
            kept,
            phi_ready,
            phi,
            sub,
            w1,
            w2,
            z,
            xp,
            az,
            aaz,
            end,
            end_at,
        } = w;
        // The road modes, hundreds on an ISO road, cost most of a step: the
        // solution at a step's end is that at the next one's start.
        let window = self.edges.partition_point(|&e| e <= mid);
        if *end_at == Some((a.to_bits(), window)) {
            xp.copy_from_slice(end);
        } else {
            self.particular(a, mid, xp);
        }
        for i in 0..n2 {
            z[i] = x[i] - xp[i];
        }
        for (j, f) in forces.iter().enumerate() {
            z[n2 + 2 * j] = f.f0 + f.f1 * (a - f.t0);
            z[n2 + 2 * j + 1] = f.f1;
        }
        z[n2 + nf2..].fill(0.0);
        for r in self.resonant.iter().filter(|r| r.start <= mid && mid < r.end) {
            let (s, c) = (r.omega * a + r.phase).sin_cos();
            z[n2 + nf2 + 2 * r.group] += r.amplitude * c;
            z[n2 + nf2 + 2 * r.group + 1] += r.amplitude * s;
        }
        let propagator: &DMatrix<f64> = if let Some(h) = h {
            // Communication points t0 + i h make steps that differ from h in
            // the last bits: exp(A h) = exp(A h_c) exp(A delta), and with
            // ||A delta||_1 <= 1e-5 the series I + A delta + (A delta)^2 / 2
            // of the second factor is exact to 1e-16 / 6 (its next term), so
            // it is applied to z (two products with A) instead of computing
            // a new exponential.
            match *kept {
                Some(hc) if (h - hc).abs() * self.norm1 <= 1e-5 => {
                    if !*phi_ready {
                        exp_into(&self.augmented, hc, phi, w1, w2);
                        *phi_ready = true;
                    }
                    let delta = h - hc;
                    if delta != 0.0 {
                        mul_vec(&self.augmented, z, az);
                        mul_vec(&self.augmented, az, aaz);
                        for i in 0..z.len() {
                            z[i] += delta * az[i] + 0.5 * delta * delta * aaz[i];
                        }
                    }
                }
                _ => {
                    exp_into(&self.augmented, h, phi, w1, w2);
                    (*kept, *phi_ready) = (Some(h), true);
                }
            }
            phi
        } else {
            exp_into(&self.augmented, b - a, sub, w1, w2);
            sub
        };
        self.particular(b, mid, xp);
        end.copy_from_slice(xp);
        *end_at = Some((b.to_bits(), window));
        mul_vec(propagator, z, x);
        for (xi, p) in x.iter_mut().zip(xp.iter()) {
            *xi += p;
        }
    }
}

/// The most coordinates a [`MultiInputSystem`] takes: its right-hand sides
/// live on the stack, so that no evaluation allocates (the full car has 7).
pub const MAX_COORDINATES: usize = 32;

impl MultiInputSystem {
    /// Needs an invertible mass matrix of at most [`MAX_COORDINATES`] rows;
    /// the stiffness may be singular. Panics otherwise: see [`Self::try_new`].
    pub fn new(m: &MultiInput) -> Self {
        Self::try_new(m).unwrap_or_else(|why| panic!("{why}"))
    }

    /// As [`Self::new`], or why not: a mass matrix that is singular in
    /// floating point, or matrices whose equations overflow (parameters
    /// each valid alone can still combine so, e.g. a tiny mass under a
    /// huge stiffness).
    pub fn try_new(m: &MultiInput) -> Result<Self, String> {
        let mass = matrix(&m.mass);
        let damping = matrix(&m.damping);
        let stiffness = matrix(&m.stiffness);
        let n = mass.nrows();
        assert!(n <= MAX_COORDINATES, "{n} coordinates, at most {MAX_COORDINATES}");
        let nf = m.forces.len();
        let mass_inv = mass
            .clone()
            .try_inverse()
            .filter(|inverse| inverse.iter().all(|x| x.is_finite()))
            .ok_or("the mass matrix is not invertible in floating point")?;
        let b_f = DMatrix::from_fn(n, nf, |i, j| m.forces[j][i]);
        let channels: Vec<_> = m
            .channels
            .iter()
            .map(|c| {
                (
                    c.road.clone(),
                    DVector::from_vec(c.b_r.clone()),
                    DVector::from_vec(c.b_rd.clone()),
                )
            })
            .collect();
        let mut edges: Vec<f64> = channels
            .iter()
            .flat_map(|(road, _, _)| road.edges(f64::NEG_INFINITY, f64::INFINITY))
            .collect();
        edges.sort_by(f64::total_cmp);
        edges.dedup();
        // Per distinct pulsation: resonant, or the LU of its dynamic stiffness.
        type Lu = nalgebra::LU<Complex<f64>, nalgebra::Dyn, nalgebra::Dyn>;
        let mut solvers: HashMap<u64, Option<Lu>> = HashMap::new();
        let mut modes: Vec<Mode> = Vec::new();
        let mut mode_index: HashMap<[u64; 3], usize> = HashMap::new();
        let mut resonant = Vec::new();
        let mut groups: Vec<(usize, f64)> = Vec::new();
        for (index, (road, b_r, b_rd)) in channels.iter().enumerate() {
            for c in &road.cosines {
                let solver = solvers.entry(c.omega.to_bits()).or_insert_with(|| {
                    (!is_resonant(&mass, &damping, &stiffness, c.omega))
                        .then(|| dynamic_stiffness(&mass, &damping, &stiffness, c.omega).lu())
                });
                match solver {
                    Some(lu) => {
                        let rhs = b_r.map(|v| Complex::new(v, 0.0)) + b_rd.map(|v| Complex::new(0.0, c.omega * v));
                        let scale = Complex::from_polar(c.amplitude, c.phase);
                        let q: Vec<Complex<f64>> = match lu.solve(&rhs) {
                            Some(q) => q.iter().map(|q| q * scale).collect(),
                            // Not resonant: only a NaN fails, and poisons.
                            None => vec![Complex::new(f64::NAN, f64::NAN); n],
                        };
                        let key = [c.omega.to_bits(), c.start.to_bits(), c.end.to_bits()];
                        match mode_index.get(&key) {
                            Some(&i) => modes[i].q.iter_mut().zip(&q).for_each(|(a, b)| *a += b),
                            None => {
                                mode_index.insert(key, modes.len());
                                modes.push(Mode {
                                    omega: c.omega,
                                    start: c.start,
                                    end: c.end,
                                    q,
                                });
                            }
                        }
                    }
                    None => {
                        let group = groups
                            .iter()
                            .position(|&(ch, w)| ch == index && w == c.omega)
                            .unwrap_or_else(|| {
                                groups.push((index, c.omega));
                                groups.len() - 1
                            });
                        resonant.push(Resonant {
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
        }
        let size = 2 * n + 2 * nf + 2 * groups.len();
        let mut a = DMatrix::zeros(size, size);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-&mass_inv * &stiffness));
        a.view_mut((n, n), (n, n)).copy_from(&(-&mass_inv * &damping));
        let force_gain = &mass_inv * &b_f;
        for j in 0..nf {
            let k = 2 * n + 2 * j;
            a.view_mut((n, k), (n, 1)).copy_from(&force_gain.column(j));
            a[(k, k + 1)] = 1.0;
        }
        // s = a (cos, sin)(w t + phi): r = s_0, r' = -w s_1.
        for (g, &(ch, w)) in groups.iter().enumerate() {
            let k = 2 * n + 2 * nf + 2 * g;
            let (_, b_r, b_rd) = &channels[ch];
            a.view_mut((n, k), (n, 1)).copy_from(&(&mass_inv * b_r));
            a.view_mut((n, k + 1), (n, 1)).copy_from(&(&mass_inv * b_rd * -w));
            a[(k, k + 1)] = -w;
            a[(k + 1, k)] = w;
        }
        let norm1 = a
            .column_iter()
            .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        if !norm1.is_finite() {
            return Err("the equations of motion overflow (M^-1 K, M^-1 C or the road's gains)".into());
        }
        Ok(Self {
            derived: Arc::new(Derived {
                n,
                forces: nf,
                norm1,
                mass_inv,
                damping,
                stiffness,
                b_f,
                channels,
                augmented: a,
                modes,
                resonant,
                edges,
            }),
            work: Workspace::default(),
        })
    }

    /// The whole step whose exponential the stepper keeps: the first it
    /// took, or the last that differed from it by more than rounding. Steps
    /// within `1e-5 / ||A||_1` of it use its exponential with a series
    /// correction, so a run's last bits depend on it: a copy restored with
    /// [`Self::keep_step`] goes on bit for bit as the run that returned it.
    pub fn kept_step(&self) -> Option<f64> {
        self.work.kept
    }

    /// Makes the next steps use the exponential of `step` (computed when
    /// first needed), as the run that returned it from [`Self::kept_step`]
    /// did; `None` as a new system.
    pub fn keep_step(&mut self, step: Option<f64>) {
        if self.work.kept.map(f64::to_bits) != step.map(f64::to_bits) {
            (self.work.kept, self.work.phi_ready) = (step, false);
        }
    }

    /// The number `n` of coordinates (the state `[q, q']` has `2 n`).
    pub fn coordinates(&self) -> usize {
        self.derived.n
    }

    /// How many road cosines are carried by augmented states.
    pub fn resonant_cosines(&self) -> usize {
        self.derived.resonant.len()
    }

    /// The road of channel `c`.
    pub fn road(&self, c: usize) -> &Road {
        &self.derived.channels[c].0
    }

    /// The smallest window edge of any road strictly inside `(after, before)`.
    pub fn next_edge(&self, after: f64, before: f64) -> Option<f64> {
        self.derived.next_edge(after, before)
    }

    /// Advances `x = [q, q']` (length `2 n`) from `t0` by `h` with one
    /// linear force per column of `B_f`, exactly; allocates nothing after
    /// the first call.
    pub fn step_slice(&mut self, x: &mut [f64], t0: f64, h: f64, forces: &[LinearForce]) {
        let d = &*self.derived;
        assert_eq!(x.len(), 2 * d.n, "a state [q, q'] of length 2 n");
        assert_eq!(forces.len(), d.forces, "one force per column of B_f");
        let w = &mut self.work;
        w.ensure(d.n, d.augmented.nrows());
        let t1 = t0 + h;
        let mut a = t0;
        while let Some(edge) = d.next_edge(a, t1) {
            d.sub_step(w, x, (a, edge), None, forces);
            a = edge;
        }
        d.sub_step(w, x, (a, t1), (a == t0).then_some(h), forces);
    }

    /// `M^-1 (rhs)` row by row into `out`, where `rhs(k)` is row `k`.
    fn solve_mass(&self, rhs: impl Fn(usize) -> f64, out: &mut [f64]) {
        let d = &*self.derived;
        // Each row once: a row sums the roads' cosines (hundreds on an ISO
        // road), so evaluating it inside the product cost n times as much.
        let mut rows = [0.0; MAX_COORDINATES];
        for (k, row) in rows[..d.n].iter_mut().enumerate() {
            *row = rhs(k);
        }
        for (i, o) in out.iter_mut().enumerate() {
            *o = (0..d.n).map(|k| d.mass_inv[(i, k)] * rows[k]).sum();
        }
    }

    /// `q''` of the state `[q, q']` at `t` under the forces `f`, into `out`
    /// (length `n`), without allocating.
    pub fn acceleration_into(&self, x: &[f64], t: f64, f: &[f64], out: &mut [f64]) {
        let d = &*self.derived;
        let (q, qd) = x.split_at(d.n);
        self.solve_mass(
            |k| {
                let mut sum = 0.0;
                for j in 0..d.n {
                    sum -= d.damping[(k, j)] * qd[j] + d.stiffness[(k, j)] * q[j];
                }
                for (road, b_r, b_rd) in &d.channels {
                    if b_r[k] != 0.0 || b_rd[k] != 0.0 {
                        let (r, rd) = road.at(t);
                        sum += b_r[k] * r + b_rd[k] * rd;
                    }
                }
                sum + (0..d.forces).map(|j| d.b_f[(k, j)] * f[j]).sum::<f64>()
            },
            out,
        );
    }

    /// The change of `q''` for a change `dx` of the state and `df` of the
    /// forces (the equations are linear in them): `M^-1 (B_f df - C dq' -
    /// K dq)`, into `out`.
    pub fn acceleration_response_into(&self, dx: &[f64], df: &[f64], out: &mut [f64]) {
        let d = &*self.derived;
        let (q, qd) = dx.split_at(d.n);
        self.solve_mass(
            |k| {
                let mut sum = 0.0;
                for j in 0..d.n {
                    sum -= d.damping[(k, j)] * qd[j] + d.stiffness[(k, j)] * q[j];
                }
                sum + (0..d.forces).map(|j| d.b_f[(k, j)] * df[j]).sum::<f64>()
            },
            out,
        );
    }

    /// `q'''` given `q'` and `q''` at `t` and the forces' rates `f_rate`,
    /// into `out`: the time derivative of the equations of motion.
    pub fn jerk_into(&self, qd: &[f64], qdd: &[f64], t: f64, f_rate: &[f64], out: &mut [f64]) {
        let d = &*self.derived;
        self.solve_mass(
            |k| {
                let mut sum = 0.0;
                for j in 0..d.n {
                    sum -= d.damping[(k, j)] * qdd[j] + d.stiffness[(k, j)] * qd[j];
                }
                for (road, b_r, b_rd) in &d.channels {
                    if b_r[k] != 0.0 || b_rd[k] != 0.0 {
                        let (_, rd) = road.at(t);
                        sum += b_r[k] * rd + b_rd[k] * road.acceleration(t);
                    }
                }
                sum + (0..d.forces).map(|j| d.b_f[(k, j)] * f_rate[j]).sum::<f64>()
            },
            out,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harmonic::{HarmonicSystem, Matrices};

    type Rows = Vec<Vec<f64>>;

    fn two_dof() -> (Rows, Rows, Rows) {
        (
            vec![vec![300.0, 0.0], vec![0.0, 40.0]],
            vec![vec![1500.0, -1500.0], vec![-1500.0, 1500.0]],
            vec![vec![2e4, -2e4], vec![-2e4, 2.2e5]],
        )
    }

    #[test]
    fn one_channel_and_one_force_equal_the_harmonic_system() {
        // The same quarter car (body, hub) by both steppers: the force by
        // augmented states here, by its particular solution there.
        let (mass, damping, stiffness) = two_dof();
        let mut road = Road::iso8608(2, 20.0, 3, 0.011, 2.83, 200);
        road.cosines.extend(Road::bump(0.05, 2.0, 3.0, 20.0).cosines);
        let (b_r, b_rd, b_f) = (vec![0.0, 2e5], vec![0.0, 0.0], vec![-1.0, 1.0]);
        let mut multi = MultiInputSystem::new(&MultiInput {
            mass: mass.clone(),
            damping: damping.clone(),
            stiffness: stiffness.clone(),
            channels: vec![Channel {
                road: road.clone(),
                b_r: b_r.clone(),
                b_rd: b_rd.clone(),
            }],
            forces: vec![b_f.clone()],
        });
        let mut single = HarmonicSystem::new(
            &Matrices {
                mass,
                damping,
                stiffness,
                road: b_r,
                road_rate: b_rd,
                force: b_f,
            },
            road,
        );
        let (mut x, mut y) = ([0.0; 4], [0.0; 4]);
        let mut err: f64 = 0.0;
        for i in 0..500 {
            let t = i as f64 * 1e-3;
            let f = LinearForce {
                f0: 100.0 * (3.0 * t).sin(),
                f1: 300.0 * (3.0 * t).cos(),
                t0: t,
            };
            multi.step_slice(&mut x, t, 1e-3, &[f]);
            single.step_slice(&mut y, t, 1e-3, f);
            for k in 0..4 {
                err = err.max((x[k] - y[k]).abs() / (1.0 + y[k].abs()));
            }
        }
        // Both exact: they differ by rounding only (two different exponentials).
        assert!(err < 1e-12, "{err:e}");
    }

    /// [`two_dof`] on an ISO 8608 road (50 cosines), pushed by one force.
    fn two_dof_on_an_iso_road() -> MultiInput {
        let (mass, damping, stiffness) = two_dof();
        MultiInput {
            mass,
            damping,
            stiffness,
            channels: vec![Channel {
                road: Road::iso8608(2, 20.0, 3, 0.011, 2.83, 50),
                b_r: vec![0.0, 2e5],
                b_rd: vec![0.0, 0.0],
            }],
            forces: vec![vec![-1.0, 1.0]],
        }
    }

    #[test]
    fn steps_a_few_bits_off_the_cached_one_equal_fresh_exponentials() {
        // Communication points far from 0 make the steps t_(i+1) - t_i differ
        // from 1 ms in the last bits (here by up to ~1e-13 s): the cached
        // exponential with its series correction against a fresh
        // exponential per step (a clone starts with an empty cache).
        let system = MultiInputSystem::new(&two_dof_on_an_iso_road());
        let mut cached = system.clone();
        let (mut x, mut y) = ([0.0; 4], [0.0; 4]);
        let t0 = 1000.3;
        let mut distinct = std::collections::BTreeSet::new();
        let (mut err, mut scale): (f64, [f64; 4]) = (0.0, [0.0; 4]);
        for i in 0..300 {
            let (a, b) = (t0 + i as f64 * 1e-3, t0 + (i + 1) as f64 * 1e-3);
            distinct.insert((b - a).to_bits());
            let f = [LinearForce {
                f0: 50.0,
                f1: 10.0,
                t0: a,
            }];
            cached.step_slice(&mut x, a, b - a, &f);
            system.clone().step_slice(&mut y, a, b - a, &f);
            for k in 0..4 {
                err = err.max((x[k] - y[k]).abs());
                scale[k] = scale[k].max(y[k].abs());
            }
        }
        assert!(distinct.len() > 1, "the steps differ");
        // Two ways to the same exponential differ by its rounding (scaling
        // and squaring: ~1e-15 a step), over 300 steps: measured 1.2e-13 of
        // the smallest signal; the cached exponential without the correction
        // is 2.9e-9 off.
        let relative = err / scale.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!(relative < 1e-12, "{relative:e}");
    }

    #[test]
    fn a_clone_or_a_new_system_keeping_the_step_goes_on_bit_for_bit() {
        // Steps that differ from the first in the last bits (t far from 0)
        // use its exponential with a correction: a copy must use the same
        // one, not that of its own first step, to give the same bits.
        let input = two_dof_on_an_iso_road();
        let mut run = MultiInputSystem::new(&input);
        let step = |s: &mut MultiInputSystem, x: &mut [f64; 4], i: usize| {
            let (a, b) = (1000.3 + i as f64 * 1e-3, 1000.3 + (i + 1) as f64 * 1e-3);
            let f = [LinearForce {
                f0: 50.0,
                f1: 10.0,
                t0: a,
            }];
            s.step_slice(x, a, b - a, &f);
        };
        let mut x = [0.0; 4];
        for i in 0..50 {
            step(&mut run, &mut x, i);
        }
        let mut copy = run.clone();
        let mut rebuilt = MultiInputSystem::new(&input);
        rebuilt.keep_step(run.kept_step());
        let mut forgetful = MultiInputSystem::new(&input);
        let (mut y, mut z, mut w) = (x, x, x);
        for i in 50..300 {
            step(&mut run, &mut x, i);
            step(&mut copy, &mut y, i);
            step(&mut rebuilt, &mut z, i);
            step(&mut forgetful, &mut w, i);
        }
        let bits = |v: &[f64; 4]| v.map(f64::to_bits);
        assert_eq!(bits(&y), bits(&x), "clone");
        assert_eq!(bits(&z), bits(&x), "a new system keeping the step");
        // Without it the copy keeps its own first step: the test can tell.
        assert_ne!(bits(&w), bits(&x), "a new system that forgot the step");
    }

    #[test]
    fn the_particular_solution_kept_from_a_step_end_is_the_one_computed_again() {
        // A bump (windows with edges inside steps) on one channel, an ISO
        // road on the other: a run that reuses each step's end against one
        // cloned before every step (an empty cache, the same kept step).
        let (mass, damping, stiffness) = two_dof();
        let mut run = MultiInputSystem::new(&MultiInput {
            mass,
            damping,
            stiffness,
            channels: vec![
                Channel {
                    road: Road::bump(0.05, 0.5, 1.0, 10.0),
                    b_r: vec![0.0, 2e5],
                    b_rd: vec![0.0, 0.0],
                },
                Channel {
                    road: Road::iso8608(3, 20.0, 7, 0.011, 2.83, 40),
                    b_r: vec![0.0, 1e5],
                    b_rd: vec![0.0, 50.0],
                },
            ],
            forces: vec![vec![-1.0, 1.0]],
        });
        let mut fresh = run.clone();
        let split = run.clone();
        let (mut x, mut y, mut z) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        let (mut edges, mut err, mut scale) = (0, 0.0_f64, 0.0_f64);
        for i in 0..300 {
            let (a, b) = (i as f64 * 7e-4, (i + 1) as f64 * 7e-4);
            let f = [LinearForce {
                f0: 50.0,
                f1: -10.0,
                t0: a,
            }];
            run.step_slice(&mut x, a, b - a, &f);
            let mut copy = fresh.clone();
            copy.step_slice(&mut y, a, b - a, &f);
            fresh = copy;
            // Each piece between edges a step of its own, on a new copy:
            // no end is reused, across an edge least of all.
            let mut t = a;
            while t < b {
                let piece_end = split.next_edge(t, b).unwrap_or(b);
                edges += (piece_end < b) as usize;
                split.clone().step_slice(&mut z, t, piece_end - t, &f);
                t = piece_end;
            }
            for k in 0..4 {
                err = err.max((x[k] - z[k]).abs());
                scale = scale.max(z[k].abs());
            }
        }
        assert!(edges >= 2, "the bump's edges fall inside steps");
        assert_eq!(x.map(f64::to_bits), y.map(f64::to_bits));
        // The pieces' exponentials are computed otherwise (as whole steps):
        // rounding, ~1e-15 a step; an end reused across an edge is 1e-2 off.
        assert!(err < 1e-12 * scale, "{err:e} of {scale:e}");
    }

    #[test]
    fn a_free_body_with_a_singular_stiffness_is_stepped_exactly() {
        // A mass on nothing (K = 0) pushed by F = f0 + f1 t: x = f0 t^2 / 2m
        // + f1 t^3 / 6m, and a constant road term (w = 0, resonant) on a
        // second, sprung coordinate: y = r (1 - cos(w0 t)).
        let mut system = MultiInputSystem::new(&MultiInput {
            mass: vec![vec![2.0, 0.0], vec![0.0, 1.0]],
            damping: vec![vec![0.0; 2]; 2],
            stiffness: vec![vec![0.0, 0.0], vec![0.0, 4.0]],
            channels: vec![Channel {
                road: Road {
                    cosines: vec![crate::road::Cosine {
                        amplitude: 0.3,
                        omega: 0.0,
                        phase: 0.0,
                        start: f64::NEG_INFINITY,
                        end: f64::INFINITY,
                    }],
                },
                b_r: vec![0.0, 4.0],
                b_rd: vec![0.0, 0.0],
            }],
            forces: vec![vec![1.0, 0.0]],
        });
        assert_eq!(system.resonant_cosines(), 1);
        let mut x = [0.0; 4];
        let f = LinearForce {
            f0: 3.0,
            f1: 1.5,
            t0: 0.0,
        };
        for i in 0..2000 {
            system.step_slice(&mut x, i as f64 * 1e-3, 1e-3, &[f]);
        }
        let t: f64 = 2.0;
        let body = 3.0 * t * t / 4.0 + 1.5 * t.powi(3) / 12.0;
        let hub = 0.3 * (1.0 - (2.0 * t).cos());
        assert!((x[0] - body).abs() < 1e-12 * body, "{} vs {body}", x[0]);
        assert!((x[1] - hub).abs() < 1e-13, "{} vs {hub}", x[1]);
        let mut a = [0.0; 2];
        system.acceleration_into(&x, t, &[3.0 + 1.5 * t], &mut a);
        assert!((a[0] - (3.0 + 1.5 * t) / 2.0).abs() < 1e-14);
    }
}
