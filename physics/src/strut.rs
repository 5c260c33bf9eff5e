//! The BS-EHSA as a two-terminal strut: the same spring, ball screw, gearhead
//! and generator as [`crate::Harvester`], without a sprung mass inside. Its
//! ends move as the importer says (top: the body corner, bottom: the hub),
//! so the strut has no dynamics of its own: with the stroke `z = x_top -
//! x_bottom` its force is `F = k z + c_eq z' + b z''` (Eq. 5 plus the
//! spring, `b` the inertance of the rotating parts, Eq. 7 less `m`), and the
//! only states are the energies, integrals of `g z'^2`.
//!
//! Over a step each end's velocity is the polynomial its value and input
//! derivatives give, so the energies are integrated exactly for such inputs.

use super::Params;
use serde::{Deserialize, Serialize};

/// Highest input derivative order accepted (as the harvester's stepper).
pub const MAX_STRUT_INPUT_DERIVATIVE_ORDER: usize = 2;

/// One end's motion (absolute, positive up).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EndMotion<T = f64> {
    /// Position, m.
    pub x: T,
    /// Velocity, m/s.
    pub v: T,
    /// Acceleration, m/s^2.
    pub a: T,
}

/// `[first, second]` time derivative of each of an end's inputs.
pub type EndRates = EndMotion<[f64; MAX_STRUT_INPUT_DERIVATIVE_ORDER]>;

/// The strut with its energy state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Strut {
    /// The harvester's parameters; the sprung mass, the internal sine and
    /// the initial conditions do not enter.
    pub params: Params,
    /// Load resistance, Ohm, held over a step.
    pub r_load: f64,
    /// Body corner.
    pub top: EndMotion,
    /// Hub.
    pub bottom: EndMotion,
    /// Input derivatives of the top, over the next step only.
    pub top_rates: EndRates,
    /// Input derivatives of the bottom, over the next step only.
    pub bottom_rates: EndRates,
    /// Energy delivered to the load since the start, J.
    pub e_load: f64,
    /// Energy lost in the internal resistance since the start, J.
    pub e_int: f64,
    /// Absolute time, s.
    pub time: f64,
    /// Time at the start of the run, s.
    pub start_time: f64,
}

/// `(a + b t + c t^2)^2` integrated over `[0, h]`.
fn integral_of_square(a: f64, b: f64, c: f64, h: f64) -> f64 {
    h * (a * a + h * (a * b + h * ((b * b + 2.0 * a * c) / 3.0 + h * (b * c / 2.0 + h * c * c / 5.0))))
}

impl Strut {
    /// Both ends at rest at 0, 490 Ohm (the paper's load), no energy yet.
    pub fn new(params: Params, start_time: f64) -> Self {
        Self {
            params,
            r_load: 490.0,
            top: EndMotion::default(),
            bottom: EndMotion::default(),
            top_rates: EndRates::default(),
            bottom_rates: EndRates::default(),
            e_load: 0.0,
            e_int: 0.0,
            time: start_time,
            start_time,
        }
    }

    /// Restarts the energies and the clock, keeping parameters, inputs and
    /// the input derivatives set for the first step.
    pub fn restart(&mut self, start_time: f64) {
        self.e_load = 0.0;
        self.e_int = 0.0;
        self.time = start_time;
        self.start_time = start_time;
    }

    /// Stroke `x_top - x_bottom`, m.
    pub fn stroke(&self) -> f64 {
        self.top.x - self.bottom.x
    }

    /// Stroke velocity, m/s.
    pub fn stroke_velocity(&self) -> f64 {
        self.top.v - self.bottom.v
    }

    /// Stroke acceleration, m/s^2.
    pub fn stroke_acceleration(&self) -> f64 {
        self.top.a - self.bottom.a
    }

    /// Equivalent damping at the current load (Eq. 8), N s/m.
    pub fn damping(&self) -> f64 {
        self.params.damping(self.r_load)
    }

    /// Inertance of the rotating parts at the stroke (Eq. 7 less `m`), kg.
    pub fn inertance(&self) -> f64 {
        self.params.added_mass()
    }

    /// Strut force `k z + c_eq z' + b z''`, N: on the bottom end positive up
    /// (in tension, pulling the ends together), its reaction on the top.
    pub fn force(&self) -> f64 {
        self.params.k * self.stroke()
            + self.damping() * self.stroke_velocity()
            + self.inertance() * self.stroke_acceleration()
    }

    /// Power into the load, `I^2 R_load`, W.
    pub fn load_power(&self) -> f64 {
        let v = self.stroke_velocity();
        self.params.load_power_gain(self.r_load) * v * v
    }

    /// Power lost in the internal resistance, `I^2 R_int`, W.
    pub fn internal_power(&self) -> f64 {
        let v = self.stroke_velocity();
        self.params.internal_power_gain(self.r_load) * v * v
    }

    /// Generator current, `V_emf / (R_int + R_load)`, A (signed with `z'`).
    pub fn current(&self) -> f64 {
        self.params.emf_per_velocity() * self.stroke_velocity() / (self.params.r_int + self.r_load)
    }

    /// First derivative of the stroke, its velocity and its acceleration,
    /// from the input derivatives of the first order.
    pub fn stroke_rates(&self) -> [f64; 3] {
        let (t, b) = (&self.top_rates, &self.bottom_rates);
        [t.x[0] - b.x[0], t.v[0] - b.v[0], t.a[0] - b.a[0]]
    }

    /// Time derivative of the force now, N/s.
    pub fn force_rate(&self) -> f64 {
        let [dz, dv, da] = self.stroke_rates();
        self.params.k * dz + self.damping() * dv + self.inertance() * da
    }

    /// Time derivative of the load and internal power now, W/s.
    pub fn power_rates(&self) -> [f64; 2] {
        let dv = self.stroke_rates()[1];
        let twice_v_dv = 2.0 * self.stroke_velocity() * dv;
        [
            self.params.load_power_gain(self.r_load) * twice_v_dv,
            self.params.internal_power_gain(self.r_load) * twice_v_dv,
        ]
    }

    /// Advances by `h > 0`: the energies gain the exact integral of
    /// `g z'(t)^2` with `z'` the velocity polynomial of the inputs and their
    /// derivatives; each input moves along its polynomial to the step's end,
    /// and the input derivatives are cleared (they hold for one step).
    pub fn step(&mut self, h: f64) {
        let (t, b) = (self.top_rates, self.bottom_rates);
        let v = self.stroke_velocity();
        let [v1, v2] = [t.v[0] - b.v[0], t.v[1] - b.v[1]];
        let square = integral_of_square(v, v1, 0.5 * v2, h);
        self.e_load += self.params.load_power_gain(self.r_load) * square;
        self.e_int += self.params.internal_power_gain(self.r_load) * square;
        let advance = |x: &mut f64, [r1, r2]: [f64; 2]| *x += h * (r1 + 0.5 * h * r2);
        for (end, rates) in [(&mut self.top, t), (&mut self.bottom, b)] {
            advance(&mut end.x, rates.x);
            advance(&mut end.v, rates.v);
            advance(&mut end.a, rates.a);
        }
        self.top_rates = EndRates::default();
        self.bottom_rates = EndRates::default();
        self.time += h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Harvester, Inputs, Quantity};

    /// Three-point Gauss-Legendre on `[0, h]`: exact for degree 5, so for
    /// the square of a quadratic (degree 4). Independent of the closed form.
    fn gauss3(f: impl Fn(f64) -> f64, h: f64) -> f64 {
        let r = (0.6f64).sqrt();
        let node = |x: f64| 0.5 * h * (1.0 + x);
        0.5 * h * (5.0 / 9.0 * f(node(-r)) + 8.0 / 9.0 * f(node(0.0)) + 5.0 / 9.0 * f(node(r)))
    }

    #[test]
    fn force_at_table_1_uses_the_paper_damping_and_inertance() {
        let mut s = Strut::new(Params::PAPER, 0.0);
        s.r_load = 10.0;
        s.top = EndMotion {
            x: 0.01,
            v: 0.2,
            a: 3.0,
        };
        s.bottom = EndMotion {
            x: 0.002,
            v: -0.1,
            a: -1.0,
        };
        // c_eq(10 Ohm) = 1724.55 N s/m (paper, two decimals), b = 16.0025 kg
        // (model notes, four decimals): the force to their rounding.
        let expected = 73320.0 * 0.008 + 1724.55 * 0.3 + 16.0025 * 4.0;
        assert!((s.force() - expected).abs() < 0.005 * 0.3 + 5e-5 * 4.0, "{}", s.force());
    }

    #[test]
    fn strut_agrees_with_the_harvester_driven_by_the_same_motion() {
        // A BS-EHSA whose body moves as the top and base as the bottom has
        // F_base = k z + c_eq z' + b z'' and the same P_load: the strut must
        // give both from the two ends' motion alone.
        let p = Params::PAPER;
        let inputs = Inputs {
            y_base: 0.003,
            v_base: -0.2,
            a_base: 4.0,
            ..Inputs::PAPER
        };
        let mut h = Harvester::new(
            Params {
                z0: 0.004,
                v0: 0.3,
                ..p
            },
            inputs,
            0.0,
        );
        h.step(0.0123);
        let q = h.quantities();
        let mut s = Strut::new(p, 0.0);
        s.r_load = inputs.r_load;
        s.top = EndMotion {
            x: q[Quantity::XBody as usize],
            v: q[Quantity::VBody as usize],
            a: q[Quantity::ABody as usize],
        };
        let base_a = q[Quantity::ABody as usize] - q[Quantity::A as usize];
        s.bottom = EndMotion {
            x: q[Quantity::XBody as usize] - h.z,
            v: q[Quantity::VBody as usize] - h.v,
            a: base_a,
        };
        let scale = q[Quantity::FBase as usize].abs();
        assert!(
            (s.force() - q[Quantity::FBase as usize]).abs() < 1e-12 * scale,
            "{} vs {}",
            s.force(),
            q[Quantity::FBase as usize]
        );
        assert!((s.load_power() - q[Quantity::PLoad as usize]).abs() < 1e-12 * q[Quantity::PLoad as usize]);
        assert!((s.internal_power() - q[Quantity::PInt as usize]).abs() < 1e-12 * q[Quantity::PInt as usize]);
    }

    #[test]
    fn energies_are_exact_for_quadratic_velocities() {
        let mut s = Strut::new(Params::PAPER, 1.0);
        s.r_load = 100.0;
        s.top.v = 0.3;
        s.bottom.v = -0.05;
        s.top_rates.v = [2.0, -40.0];
        s.bottom_rates.v = [-1.0, 15.0];
        let h = 0.07;
        let v = |t: f64| 0.35 + 3.0 * t - 27.5 * t * t;
        let square = gauss3(|t| v(t) * v(t), h);
        let (gl, gi) = (
            Params::PAPER.load_power_gain(100.0),
            Params::PAPER.internal_power_gain(100.0),
        );
        s.step(h);
        // A handful of roundings on values of order 1: 1e-14 relative.
        assert!(
            (s.e_load - gl * square).abs() < 1e-14 * gl * square,
            "{} vs {}",
            s.e_load,
            gl * square
        );
        assert!((s.e_int - gi * square).abs() < 1e-14 * gi * square);
        assert!((s.stroke_velocity() - v(h)).abs() < 1e-15);
        assert_eq!(s.top_rates, EndRates::default());
        assert_eq!(s.time, 1.07);
    }

    #[test]
    fn one_long_step_equals_many_short_ones_for_a_linear_velocity() {
        // Piecewise the same line: the energies add up to the one-step value.
        let setup = || {
            let mut s = Strut::new(Params::PAPER, 0.0);
            s.top.v = 0.1;
            s.top.a = 2.0;
            s
        };
        let mut long = setup();
        long.top_rates.v = [2.0, 0.0];
        long.step(0.5);
        let mut short = setup();
        for _ in 0..500 {
            short.top_rates.v = [short.top.a, 0.0];
            short.step(1e-3);
        }
        assert!((long.e_load - short.e_load).abs() < 1e-12 * long.e_load);
        assert!((long.top.v - short.top.v).abs() < 1e-13);
    }

    #[test]
    fn force_and_power_rates_match_finite_differences_of_a_step() {
        let mut s = Strut::new(Params::PAPER, 0.0);
        s.r_load = 50.0;
        s.top = EndMotion {
            x: 0.01,
            v: 0.4,
            a: -2.0,
        };
        s.top_rates = EndMotion {
            x: [0.4, -2.0],
            v: [-2.0, 7.0],
            a: [7.0, 0.0],
        };
        let (f0, df) = (s.force(), s.force_rate());
        let [dp, _] = s.power_rates();
        let p0 = s.load_power();
        let h = 1e-6;
        let mut ahead = s.clone();
        ahead.step(h);
        // One-sided difference: error ~ h f''/2, relative 1e-5 here.
        assert!(((ahead.force() - f0) / h - df).abs() < 1e-4 * df.abs(), "{df}");
        assert!(((ahead.load_power() - p0) / h - dp).abs() < 1e-4 * dp.abs(), "{dp}");
    }
}
