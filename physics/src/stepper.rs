//! Exact time stepping of the linear BS-EHSA model.
//!
//! Over one step the base acceleration is the internal sine plus a quadratic
//! polynomial in time (the external input and its first two derivatives), so
//! the model together with the excitation is the linear time-invariant system
//! `xi' = M xi` with `xi = [z, v, sin(w t), cos(w t), a, a', a'']`. Its step
//! `xi(t + h) = exp(M h) xi(t)` is exact at any `h`, and so is the load energy
//! `integral v^2 dt = xi^T G xi` with Van Loan's block exponential for `G`.

use super::outputs::{self, Point, Quantity, stroke_acceleration};
use super::{Inputs, Params};
use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

/// Size of the augmented state.
const N: usize = 7;
type Mat = SMatrix<f64, N, N>;
type Mat2 = SMatrix<f64, { 2 * N }, { 2 * N }>;

/// Highest input-derivative order that the step integrates exactly.
pub const MAX_INPUT_DERIVATIVE_ORDER: usize = 2;

/// Input derivatives `[first, second]` per input.
pub type InputRates = Inputs<[f64; MAX_INPUT_DERIVATIVE_ORDER]>;

/// No input derivatives: inputs held over the step.
const NO_RATES: InputRates = Inputs {
    r_load: [0.0; 2],
    y_base: [0.0; 2],
    v_base: [0.0; 2],
    a_base: [0.0; 2],
};

/// The `M` of the augmented system, exposed for tests and studies.
pub fn augmented_matrix(p: &Params, r_load: f64) -> SMatrix<f64, 7, 7> {
    let m_eq = p.equivalent_mass();
    let c = p.damping(r_load);
    let w = p.excitation_pulsation();
    let mut a = Mat::zeros();
    a[(0, 1)] = 1.0;
    a[(1, 0)] = -p.k / m_eq;
    a[(1, 1)] = -c / m_eq;
    // -m y''/m_eq with y'' = -A w^2 sin(w t) + a_base.
    a[(1, 2)] = p.m * p.amplitude * w * w / m_eq;
    a[(1, 4)] = -p.m / m_eq;
    a[(2, 3)] = w;
    a[(3, 2)] = -w;
    a[(4, 5)] = 1.0;
    a[(5, 6)] = 1.0;
    a
}

/// `exp(M h)` and `G = integral_0^h exp(M s)^T Q exp(M s) ds` with `Q = e_v e_v^T`.
///
/// Van Loan's exponential is taken on a step short enough for it to be well
/// conditioned, then doubled back up with `G(2h) = G(h) + Phi^T G(h) Phi`.
fn discretise(m: &Mat, h: f64) -> (Mat, Mat) {
    let norm = (0..N)
        .map(|i| m.row(i).iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut doublings = 0;
    let mut h0 = h;
    while norm * h0 > 0.5 && doublings < 200 {
        h0 *= 0.5;
        doublings += 1;
    }
    if !(norm * h0 <= 0.5 && m.iter().all(|x| x.is_finite())) {
        // Beyond what 2^200 halvings bring into range, or not a number: no
        // exponential to take (nalgebra's would square up to 2^64 times). NaN
        // says so, and the FMU refuses the step.
        return (Mat::from_element(f64::NAN), Mat::from_element(f64::NAN));
    }
    let mut block = Mat2::zeros();
    block.fixed_view_mut::<N, N>(0, 0).copy_from(&(-m.transpose() * h0));
    block[(1, N + 1)] = h0; // Q = e_v e_v^T, v is state 1
    block.fixed_view_mut::<N, N>(N, N).copy_from(&(m * h0));
    let e = block.exp();
    let mut phi: Mat = e.fixed_view::<N, N>(N, N).into_owned();
    let mut gram: Mat = phi.transpose() * e.fixed_view::<N, N>(0, N);
    for _ in 0..doublings {
        gram += phi.transpose() * gram * phi;
        phi *= phi;
    }
    let gram = (gram + gram.transpose()) * 0.5;
    (phi, gram)
}

/// What one step size and one set of parameters make of the system.
#[derive(Clone, Debug)]
struct Discretisation {
    r_load: f64,
    step: f64,
    /// Rows of `exp(M h)` for z and v.
    zv: [[f64; N]; 2],
    /// `G` of [`discretise`], so that `integral v^2 = xi^T G xi`.
    gram: [[f64; N]; N],
    /// `(cos, sin)` of the excitation's angle over the step, `w h`.
    rotation: (f64, f64),
    /// Load and internal power per `v^2`.
    gains: (f64, f64),
    /// `z''` = `accel . [z, v, base acceleration]` (Eq. 6 divided by `m_eq`).
    accel: [f64; 3],
    /// `A w^2` and `A w^3`: the sine's acceleration and jerk amplitudes.
    sine: (f64, f64),
}

impl Discretisation {
    // Built once per step size and load: out of line, so that the step's own
    // frame stays small (inlined, its matrices made every step probe pages).
    #[cold]
    #[inline(never)]
    fn new(params: Params, r_load: f64, step: f64) -> Self {
        let (phi, g) = discretise(&augmented_matrix(&params, r_load), step);
        let row = |i: usize| std::array::from_fn(|j| phi[(i, j)]);
        let (sin, cos) = (params.excitation_pulsation() * step).sin_cos();
        Self {
            r_load,
            step,
            zv: [row(0), row(1)],
            gram: std::array::from_fn(|i| std::array::from_fn(|j| g[(i, j)])),
            rotation: (cos, sin),
            gains: (params.load_power_gain(r_load), params.internal_power_gain(r_load)),
            // Eq. 6 is linear in (z, v, base): its coefficients are its
            // values at the unit vectors.
            accel: {
                let c_eq = params.damping(r_load);
                let at = |z, v, base| stroke_acceleration(&params, c_eq, z, v, base);
                [at(1.0, 0.0, 0.0), at(0.0, 1.0, 0.0), at(0.0, 0.0, 1.0)]
            },
            sine: {
                let (a, w) = (params.amplitude, params.excitation_pulsation());
                (a * w * w, a * w * w * w)
            },
        }
    }
}

/// `sin` and `cos` of the excitation's phase `w t` at `time`, carried from
/// step to step by the step's rotation instead of being recomputed (a sine
/// and a cosine cost more than the rest of a step). Serialized with the
/// state, so that a restored run continues bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Phase {
    pub time: f64,
    pub sin: f64,
    pub cos: f64,
}

impl Phase {
    /// The phase at `time` of pulsation `w`: the `carried` one if `time` is
    /// within a few ulps of its, turned to `time` within [`NUDGE`], else
    /// taken afresh.
    pub(crate) fn at(carried: Option<Self>, w: f64, time: f64) -> Self {
        match carried {
            Some(p) if indistinguishable(time, p.time) => p,
            Some(p) if (w * (time - p.time)).abs() <= NUDGE => p.nudged(w * (time - p.time), time),
            _ => {
                let (sin, cos) = (w * time).sin_cos();
                Self { time, sin, cos }
            }
        }
    }

    /// Turned by the small angle `a`, to second order: the third-order term
    /// `a^3 / 6` is below 2e-19 for the `|a| <= 1e-6` this is used for.
    fn nudged(self, a: f64, time: f64) -> Self {
        let half = 0.5 * a * a;
        Self {
            time,
            sin: self.sin * (1.0 - half) + self.cos * a,
            cos: self.cos * (1.0 - half) - self.sin * a,
        }
    }
}

/// Largest angle by which a carried [`Phase`] is nudged rather than recomputed.
const NUDGE: f64 = 1e-6;

/// Times that differ by a few ulps: an importer's `t + h` against its `n h`.
/// Below that resolution of the time itself a remainder is no information:
/// the state is exact for a time that the clock cannot tell apart.
fn indistinguishable(a: f64, b: f64) -> bool {
    // |a| for the scale: within a few ulps, |a| and |b| are the same.
    (a - b).abs() <= 4.0 * f64::EPSILON * a.abs()
}

/// `a . b` over the first `n` entries (4 without the input polynomial).
fn dot_n<const M: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    (0..M).map(|i| a[i] * b[i]).sum()
}

/// `xi^T G xi` over the first `M` entries, `G` symmetric: the diagonal and
/// twice the upper triangle.
fn quadratic<const M: usize>(g: &[[f64; N]; N], xi: &[f64; N]) -> f64 {
    (0..M)
        .map(|i| xi[i] * (g[i][i] * xi[i] + 2.0 * (i + 1..M).map(|j| g[i][j] * xi[j]).sum::<f64>()))
        .sum()
}

/// Step sizes within 1e-8 of each other (relative) share one discretisation:
/// importers' `t_next - t` differ by the rounding of the time, and
/// [`Harvester::step`] integrates the small remainder by Taylor expansion.
const SHARED_STEP: f64 = 1e-8;

fn same_step(a: f64, b: f64) -> bool {
    (a - b).abs() <= SHARED_STEP * b.abs()
}

/// The BS-EHSA with its state: a pure, exactly integrated simulator.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Harvester {
    /// Read with [`Harvester::params`], changed with [`Harvester::set_params`]
    /// (which restarts the run): the cached discretisation follows them.
    params: Params,
    pub inputs: Inputs,
    /// Input derivatives at the current time, used over the next step only.
    pub input_rates: InputRates,
    /// Absolute time, s.
    pub time: f64,
    /// Time at the start of the run, s.
    pub start_time: f64,
    /// Stroke, m.
    pub z: f64,
    /// Stroke velocity, m/s.
    pub v: f64,
    /// Energy delivered to the load since the start, J.
    pub e_load: f64,
    /// Energy lost in the internal resistance since the start, J.
    pub e_int: f64,
    /// The step size the cached discretisation was built for. Kept in the
    /// serialized state so a restored run rebuilds the very same matrices.
    basis_step: Option<f64>,
    /// The excitation's phase at the end of the last step.
    pub phase: Option<Phase>,
    #[serde(skip)]
    cache: Option<Discretisation>,
}

impl Harvester {
    /// A run starting at `start_time` from the initial conditions in `params`.
    pub fn new(params: Params, inputs: Inputs, start_time: f64) -> Self {
        Self {
            z: params.z0,
            v: params.v0,
            params,
            inputs,
            input_rates: NO_RATES,
            time: start_time,
            start_time,
            e_load: 0.0,
            e_int: 0.0,
            basis_step: None,
            phase: None,
            cache: None,
        }
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// New parameters: the run restarts at its start time from their
    /// initial conditions (parameters are fixed over a run).
    pub fn set_params(&mut self, params: Params) {
        if params != self.params {
            self.cache = None;
        }
        self.params = params;
        self.restart(self.start_time);
    }

    /// Restarts the run at `start_time` from the initial conditions, keeping
    /// parameters, inputs and the input derivatives set for the first step.
    pub fn restart(&mut self, start_time: f64) {
        *self = Self {
            cache: self.cache.take(),
            input_rates: self.input_rates,
            ..Self::new(self.params, self.inputs, start_time)
        };
    }

    pub fn point(&self) -> Point<f64> {
        Point {
            time: self.time,
            elapsed: self.time - self.start_time,
            z: self.z,
            v: self.v,
            e_load: self.e_load,
            e_int: self.e_int,
        }
    }

    /// Every reported quantity now.
    pub fn quantities(&self) -> [f64; Quantity::COUNT] {
        outputs::evaluate(&self.params, &self.inputs, &self.point())
    }

    /// One reported quantity now.
    pub fn quantity(&self, q: Quantity) -> f64 {
        self.quantities()[q as usize]
    }

    /// First time derivative of every reported quantity now.
    pub fn quantity_rates(&self) -> [f64; Quantity::COUNT] {
        let first = self.input_rates.map(|_, r| r[0]);
        outputs::time_derivatives(&self.params, &self.inputs, &first, &self.point())
    }

    fn discretisation(&mut self, h: f64) -> &Discretisation {
        let step = match self.basis_step {
            Some(b) if same_step(b, h) => b,
            _ => h,
        };
        self.basis_step = Some(step);
        let stale = match &self.cache {
            // Parameters change only through set_params, which drops the cache.
            Some(d) => d.step != step || d.r_load != self.inputs.r_load,
            None => true,
        };
        if stale {
            self.cache = Some(Discretisation::new(self.params, self.inputs.r_load, step));
        }
        self.cache.as_ref().expect("just filled")
    }

    /// Advances by `h > 0` seconds, exactly. The inputs move along their
    /// polynomial to the end of the step; their derivatives are then cleared.
    pub fn step(&mut self, h: f64) {
        let w = self.params.excitation_pulsation();
        let time = self.time;
        let start = Phase::at(self.phase, w, time);
        let a = self.inputs.a_base;
        let [a1, a2] = self.input_rates.a_base;
        let xi = [self.z, self.v, start.sin, start.cos, a, a1, a2];
        let d = self.discretisation(h);
        let (g_load, g_int) = d.gains;
        let ([k_z, k_v, k_base], (sine_accel, sine_jerk)) = (d.accel, d.sine);
        // Without the input polynomial its three columns multiply zeros.
        let polynomial = a != 0.0 || a1 != 0.0 || a2 != 0.0;
        let (mut z, mut v, mut v_squared) = if polynomial {
            (
                dot_n::<N>(&d.zv[0], &xi),
                dot_n::<N>(&d.zv[1], &xi),
                quadratic::<N>(&d.gram, &xi),
            )
        } else {
            (
                dot_n::<4>(&d.zv[0], &xi),
                dot_n::<4>(&d.zv[1], &xi),
                quadratic::<4>(&d.gram, &xi),
            )
        };
        let (cos, sin) = d.rotation;
        let mut end = Phase {
            time: time + d.step,
            sin: start.sin * cos + start.cos * sin,
            cos: start.cos * cos - start.sin * sin,
        };
        let (basis, remainder) = (d.step, h - d.step);
        if remainder != 0.0 && !indistinguishable(time + h, time + basis) {
            // The last |remainder| <= 1e-8 h by Taylor expansion to second
            // order: the third-order term is below 1e-24 of the state.
            let (s, c) = (end.sin, end.cos);
            // Base acceleration and jerk: the sine's plus the input polynomial's.
            let base = -sine_accel * s + a + basis * (a1 + 0.5 * basis * a2);
            let base_jerk = -sine_jerk * c + a1 + basis * a2;
            let acceleration = k_z * z + k_v * v + k_base * base;
            let jerk = k_z * v + k_v * acceleration + k_base * base_jerk;
            let r = remainder;
            v_squared += r * v * (v + r * acceleration);
            z += r * (v + 0.5 * r * acceleration);
            v += r * (acceleration + 0.5 * r * jerk);
            end = end.nudged(w * r, time + h);
        } else {
            end.time = time + h;
        }
        self.phase = Some(end);
        self.z = z;
        self.v = v;
        self.e_load += g_load * v_squared;
        self.e_int += g_int * v_squared;
        self.advance_inputs(h);
        self.time += h;
    }

    /// Moves the inputs along their polynomials by `h` and clears their
    /// derivatives, as a step does (for a stepper that integrates the state
    /// itself: the extended one).
    #[inline]
    pub fn advance_inputs(&mut self, h: f64) {
        let rates = &self.input_rates;
        let moving = [rates.y_base, rates.v_base, rates.a_base];
        if moving.as_flattened().iter().any(|&r| r != 0.0) {
            let advance = |x: &mut f64, [r1, r2]: [f64; 2]| *x += h * (r1 + 0.5 * h * r2);
            advance(&mut self.inputs.y_base, self.input_rates.y_base);
            advance(&mut self.inputs.v_base, self.input_rates.v_base);
            advance(&mut self.inputs.a_base, self.input_rates.a_base);
            self.input_rates = NO_RATES;
        }
    }

    /// Steps from `self.time` to `t_end` with steps of at most `max_step`.
    pub fn advance_to(&mut self, t_end: f64, max_step: f64) {
        while t_end - self.time > 1e-12 * t_end.abs().max(1.0) {
            let h = (t_end - self.time).min(max_step);
            self.step(h);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gram_matches_quadrature_of_the_propagated_state() {
        // G from Van Loan and doubling against 5-point Gauss-Legendre on
        // exp(M s) taken directly, for a step that needs doublings.
        let p = Params::PAPER;
        let m = augmented_matrix(&p, 490.0);
        let h = 0.25;
        let (phi, g) = discretise(&m, h);
        let direct = (m * h).exp();
        assert!((phi - direct).norm() < 1e-12 * direct.norm());
        let nodes = [
            (0.0, 128.0 / 225.0),
            (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.906_179_845_938_664, 0.236_926_885_056_189_08),
            (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
        ];
        let pieces = 400;
        let width = h / pieces as f64;
        let mut quad = Mat::zeros();
        for i in 0..pieces {
            for (x, w) in nodes {
                let s = (i as f64 + 0.5 + 0.5 * x) * width;
                let e = (m * s).exp();
                let row = e.row(1);
                quad += row.transpose() * row * (0.5 * w * width);
            }
        }
        assert!((g - quad).norm() < 1e-11 * quad.norm(), "{}", (g - quad).norm());
    }

    #[test]
    fn polynomial_input_is_integrated_exactly() {
        // With no sine and a(t) = a0 + a1 t + a2 t^2 / 2 on a system with no
        // spring and no damping, z is the fourth-degree polynomial m/m_eq * ...
        let p = Params {
            k: 0.0,
            k_e: 0.0,
            amplitude: 0.0,
            ..Params::PAPER
        };
        let mut h = Harvester::new(p, Inputs::PAPER, 0.0);
        let (a0, a1, a2) = (2.0, -3.0, 5.0);
        h.inputs.a_base = a0;
        h.input_rates.a_base = [a1, a2];
        let t = 0.3;
        h.step(t);
        let g = -p.m / p.equivalent_mass();
        let z = g * (a0 * t * t / 2.0 + a1 * t.powi(3) / 6.0 + a2 * t.powi(4) / 24.0);
        let v = g * (a0 * t + a1 * t * t / 2.0 + a2 * t.powi(3) / 6.0);
        assert!((h.z - z).abs() < 1e-14, "{} {}", h.z, z);
        assert!((h.v - v).abs() < 1e-14);
        assert!((h.inputs.a_base - (a0 + a1 * t + a2 * t * t / 2.0)).abs() < 1e-15);
        assert_eq!(h.input_rates.a_base, [0.0, 0.0]);
    }
}
