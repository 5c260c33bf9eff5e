//! BallScrewStrut: the BS-EHSA as a two-terminal strut for a vehicle model.
//! The same spring, ball screw, gearhead and generator as BallScrewEHSA (the
//! same parameters and the same derivations in `ehsa_physics`), without the
//! sprung mass: a vehicle model owns the body, so the strut takes the motion
//! of both ends (top: body corner, bottom: hub) and returns its force,
//! `F_strut = k z + c_eq z' + b z''` with `z = x_top - x_bottom`. The only
//! states are the harvested and lost energies, integrated exactly over a
//! step for inputs given as polynomials by their derivatives.

#![forbid(unsafe_code)]

use ehsa_physics::Params;
use ehsa_physics::strut::{EndMotion, MAX_STRUT_INPUT_DERIVATIVE_ORDER, Strut};
use fmu_framework::variables::Validity::{Finite, Fraction, NonNegative, Positive};
use fmu_framework::variables::Variability::{Continuous, Discrete};
use fmu_framework::{
    DefaultExperiment, Field, InputDerivatives, Model, ModelInfo, OutputDerivatives, Row, Step, Variable, field,
};
use serde::{Deserialize, Serialize};

fmu_framework::export_fmi2!(BallScrewStrut);
fmu_framework::export_fmi3!(BallScrewStrut);

/// Position, velocity or acceleration of an end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kin {
    X,
    V,
    A,
}

/// What a row is to the model: its input derivatives and output derivatives
/// go by this.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Param,
    RLoad,
    Top(Kin),
    Bottom(Kin),
    Force,
    Stroke(Kin),
    Current,
    PLoad,
    PInt,
    ELoad,
    EInt,
    Constant,
}

/// A parameter of the harvester: fixed over a run, so the energies restart.
macro_rules! param {
    ($field:ident) => {
        Field {
            get: |s| s.strut.params.$field,
            set: |s, x| {
                s.strut.params.$field = x;
                let start = s.strut.start_time;
                s.strut.restart(start);
            },
        }
    };
}

/// Every input: the force depends on all of them.
const ALL_INPUTS: &[&str] = &["R_load", "x_top", "v_top", "a_top", "x_bottom", "v_bottom", "a_bottom"];

pub static VARIABLES: [Row<BallScrewStrut>; 29] = {
    let p = Params::PAPER;
    [
        Variable::parameter(
            "k",
            "N/m",
            p.k,
            NonNegative,
            param!(k),
            Slot::Param,
            "Total spring constant (Table 1: soft 10795, hard 73320)",
        ),
        Variable::parameter(
            "k_t",
            "N.m/A",
            p.k_t,
            NonNegative,
            param!(k_t),
            Slot::Param,
            "Torque constant of the DC motor",
        ),
        Variable::parameter(
            "k_e",
            "V.s/rad",
            p.k_e,
            NonNegative,
            param!(k_e),
            Slot::Param,
            "Back-EMF coefficient of the DC motor",
        ),
        Variable::parameter(
            "R_int",
            "Ohm",
            p.r_int,
            Positive,
            param!(r_int),
            Slot::Param,
            "Internal resistance of the DC motor",
        ),
        Variable::parameter(
            "J_m",
            "kg.m2",
            p.j_m,
            NonNegative,
            param!(j_m),
            Slot::Param,
            "Rotor inertia of the DC motor",
        ),
        Variable::parameter(
            "J_g",
            "kg.m2",
            p.j_g,
            NonNegative,
            param!(j_g),
            Slot::Param,
            "Rotor inertia of the gearhead",
        ),
        Variable::parameter(
            "J_b",
            "kg.m2",
            p.j_b,
            NonNegative,
            param!(j_b),
            Slot::Param,
            "Rotor inertia of the ball screw",
        ),
        Variable::parameter(
            "k_g",
            "1",
            p.k_g,
            Positive,
            param!(k_g),
            Slot::Param,
            "Gear ratio of the gearhead",
        ),
        Variable::parameter(
            "eta_g",
            "1",
            p.eta_g,
            Fraction,
            param!(eta_g),
            Slot::Param,
            "Efficiency of the gearhead, in (0, 1]",
        ),
        Variable::parameter(
            "lead",
            "m",
            p.lead,
            Positive,
            param!(lead),
            Slot::Param,
            "Lead of the ball screw per revolution (d = lead / 2 pi)",
        ),
        Variable::parameter(
            "eta_b",
            "1",
            p.eta_b,
            Fraction,
            param!(eta_b),
            Slot::Param,
            "Efficiency of the ball screw, in (0, 1]",
        ),
        Variable::input(
            "x_top",
            Continuous,
            "m",
            0.0,
            Finite,
            field!(strut.top.x),
            Slot::Top(Kin::X),
            "Absolute position of the top end, positive up: the body corner (FullCarRide.x_body_*, v_body_*, a_body_*)",
        ),
        Variable::input(
            "v_top",
            Continuous,
            "m/s",
            0.0,
            Finite,
            field!(strut.top.v),
            Slot::Top(Kin::V),
            "Absolute velocity of the top end, positive up: the body corner (FullCarRide.x_body_*, v_body_*, a_body_*)",
        ),
        Variable::input(
            "a_top",
            Continuous,
            "m/s2",
            0.0,
            Finite,
            field!(strut.top.a),
            Slot::Top(Kin::A),
            "Absolute acceleration of the top end, positive up: the body corner (FullCarRide.x_body_*, v_body_*, a_body_*)",
        ),
        Variable::input(
            "x_bottom",
            Continuous,
            "m",
            0.0,
            Finite,
            field!(strut.bottom.x),
            Slot::Bottom(Kin::X),
            "Absolute position of the bottom end, positive up: the hub (FullCarRide.y_hub_*, v_hub_*, a_hub_*)",
        ),
        Variable::input(
            "v_bottom",
            Continuous,
            "m/s",
            0.0,
            Finite,
            field!(strut.bottom.v),
            Slot::Bottom(Kin::V),
            "Absolute velocity of the bottom end, positive up: the hub (FullCarRide.y_hub_*, v_hub_*, a_hub_*)",
        ),
        Variable::input(
            "a_bottom",
            Continuous,
            "m/s2",
            0.0,
            Finite,
            field!(strut.bottom.a),
            Slot::Bottom(Kin::A),
            "Absolute acceleration of the bottom end, positive up: the hub (FullCarRide.y_hub_*, v_hub_*, a_hub_*)",
        ),
        Variable::input(
            "R_load",
            Discrete,
            "Ohm",
            490.0,
            NonNegative,
            field!(strut.r_load),
            Slot::RLoad,
            "External load resistance (SkyhookController.R_load or a constant); held over a step",
        ),
        Variable::output(
            "F_strut",
            Continuous,
            "N",
            |s| s.strut.force(),
            Slot::Force,
            ALL_INPUTS,
            "Strut force k z + c_eq z' + b z'' on the bottom end, positive up (in tension); its reaction acts down on the top end. Connect to FullCarRide.F_strut_*",
        ),
        Variable::output(
            "stroke",
            Continuous,
            "m",
            |s| s.strut.stroke(),
            Slot::Stroke(Kin::X),
            &["x_top", "x_bottom"],
            "Stroke z = x_top - x_bottom (from the ends' static equilibrium)",
        ),
        Variable::output(
            "v_stroke",
            Continuous,
            "m/s",
            |s| s.strut.stroke_velocity(),
            Slot::Stroke(Kin::V),
            &["v_top", "v_bottom"],
            "Stroke velocity v_top - v_bottom",
        ),
        Variable::output(
            "a_stroke",
            Continuous,
            "m/s2",
            |s| s.strut.stroke_acceleration(),
            Slot::Stroke(Kin::A),
            &["a_top", "a_bottom"],
            "Stroke acceleration a_top - a_bottom",
        ),
        Variable::output(
            "I",
            Continuous,
            "A",
            |s| s.strut.current(),
            Slot::Current,
            &["R_load", "v_top", "v_bottom"],
            "Generator current, V_emf / (R_int + R_load) (Eq. 1)",
        ),
        Variable::output(
            "P_load",
            Continuous,
            "W",
            |s| s.strut.load_power(),
            Slot::PLoad,
            &["R_load", "v_top", "v_bottom"],
            "Power into the load, I^2 R_load",
        ),
        Variable::output(
            "P_int",
            Continuous,
            "W",
            |s| s.strut.internal_power(),
            Slot::PInt,
            &["R_load", "v_top", "v_bottom"],
            "Power lost in the internal resistance, I^2 R_int",
        ),
        Variable::output(
            "E_load",
            Continuous,
            "J",
            |s| s.strut.e_load,
            Slot::ELoad,
            &[],
            "Energy delivered to the load since the start, integrated exactly over each step",
        ),
        Variable::output(
            "E_int",
            Continuous,
            "J",
            |s| s.strut.e_int,
            Slot::EInt,
            &[],
            "Energy lost in the internal resistance since the start",
        ),
        Variable::output(
            "c_eq",
            Discrete,
            "N.s/m",
            |s| s.strut.damping(),
            Slot::Constant,
            &["R_load"],
            "Equivalent damping at R_load (Eq. 8)",
        ),
        Variable::calculated(
            "b",
            "kg",
            |s| s.strut.inertance(),
            Slot::Constant,
            "Inertance of the rotating parts at the stroke (Eq. 7 less the sprung mass)",
        ),
    ]
};

/// The BallScrewStrut FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct BallScrewStrut {
    strut: Strut,
}

impl BallScrewStrut {
    pub fn strut(&self) -> &Strut {
        &self.strut
    }

    fn rates_mut(&mut self, slot: Slot) -> Option<&mut [f64; MAX_STRUT_INPUT_DERIVATIVE_ORDER]> {
        match slot {
            Slot::Top(k) => Some(kin_mut(&mut self.strut.top_rates, k)),
            Slot::Bottom(k) => Some(kin_mut(&mut self.strut.bottom_rates, k)),
            _ => None,
        }
    }

    fn check_input_derivative(&self, var: &Row<Self>, order: usize, value: f64) -> Result<(), String> {
        match var.tag {
            Slot::RLoad if value != 0.0 => Err(format!(
                "R_load is held constant over a step: its derivative of order {order} must be 0, not {value}"
            )),
            _ => Ok(()),
        }
    }

    fn set_input_derivative(&mut self, var: &Row<Self>, order: usize, value: f64) {
        if let Some(rates) = self.rates_mut(var.tag) {
            rates[order - 1] = value;
        }
    }

    fn output_derivative(&self, var: &Row<Self>, _order: usize) -> f64 {
        let s = &self.strut;
        let [dz, dv, da] = s.stroke_rates();
        let [dp_load, dp_int] = s.power_rates();
        match var.tag {
            Slot::Force => s.force_rate(),
            Slot::Stroke(Kin::X) => dz,
            Slot::Stroke(Kin::V) => dv,
            Slot::Stroke(Kin::A) => da,
            Slot::Current => s.params.emf_per_velocity() * dv / (s.params.r_int + s.r_load),
            Slot::PLoad => dp_load,
            Slot::PInt => dp_int,
            Slot::ELoad => s.load_power(),
            Slot::EInt => s.internal_power(),
            _ => 0.0,
        }
    }
}

fn kin_mut<T>(end: &mut EndMotion<T>, k: Kin) -> &mut T {
    match k {
        Kin::X => &mut end.x,
        Kin::V => &mut end.v,
        Kin::A => &mut end.a,
    }
}

impl Model for BallScrewStrut {
    type Tag = Slot;

    const INFO: ModelInfo = ModelInfo {
        model_name: "BallScrewStrut",
        model_identifier: "BallScrewStrut",
        description: "The BS-EHSA as a two-terminal strut between a body corner and a hub (no sprung mass inside): strut force and harvested energy from the motion of both ends, exact over a step",
        author: "BS-EHSA project",
        version: env!("CARGO_PKG_VERSION"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            tolerance: 1e-10,
            step_size: 1e-3,
        },
        documentation: DOCUMENTATION,
        variable_step_size: true,
    };

    fn variables() -> &'static [Row<Self>] {
        &VARIABLES
    }

    fn new() -> Self {
        Self {
            strut: Strut::new(Params::PAPER, 0.0),
        }
    }

    fn start(&mut self, start_time: f64) {
        self.strut.restart(start_time);
    }

    fn time(&self) -> f64 {
        self.strut.time
    }

    fn do_step(&mut self, time: f64, step: f64) -> Step {
        self.strut.time = time;
        self.strut.step(step);
        Step::Ok
    }

    fn check_state(&self) -> Result<(), String> {
        let s = &self.strut;
        let ends = [s.top, s.bottom].into_iter().flat_map(|e| [e.x, e.v, e.a]);
        // x * 0 is 0 for a finite x and NaN otherwise: one test for all.
        let sum = ends
            .chain([s.time, s.e_load, s.e_int])
            .fold(0.0, |sum, x| sum + x * 0.0);
        if sum != 0.0 {
            return Err("the state holds a non-finite number".into());
        }
        Ok(())
    }

    fn check_restored(&self) -> Result<(), String> {
        let s = &self.strut;
        let rates = [s.top_rates, s.bottom_rates]
            .into_iter()
            .flat_map(|e| [e.x, e.v, e.a])
            .flatten()
            .chain([s.start_time, s.r_load]);
        if !rates.into_iter().all(f64::is_finite) {
            return Err("the state holds a non-finite number".into());
        }
        // A step adds the integral of a square and moves time forward.
        if s.e_load < 0.0 || s.e_int < 0.0 || s.time < s.start_time || s.r_load < 0.0 {
            return Err("the state has negative energy or load, or a time before its start".into());
        }
        self.check_state()
    }

    const INPUT_DERIVATIVES: Option<InputDerivatives<Self>> = Some(InputDerivatives {
        max_order: MAX_STRUT_INPUT_DERIVATIVE_ORDER,
        check: Self::check_input_derivative,
        set: Self::set_input_derivative,
    });
    const OUTPUT_DERIVATIVES: Option<OutputDerivatives<Self>> = Some(OutputDerivatives {
        max_order: 1,
        get: |m, var, order| m.output_derivative(var, order),
    });
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION: &str = r#"
<h2>Model</h2>
<p>The ball-screw harvester of BallScrewEHSA (spring <code>k</code> in parallel with a ball
screw, gearhead and DC generator into <code>R_load</code>, Table 1 of the paper by default) as a
strut between two moving ends, for a vehicle model that carries the body itself (FullCarRide).
With the stroke <code>z = x_top - x_bottom</code>:</p>
<ul>
<li><code>F_strut = k z + c_eq z' + b z''</code>, <code>c_eq</code> of Eq. 8 at <code>R_load</code>,
<code>b</code> the inertance of the rotating parts (Eq. 7 less the sprung mass, 16.0 kg for
Table 1); positive up on the bottom end (in tension), the reaction down on the top end, the sign of
BallScrewEHSA's <code>F_base</code> and of <code>FullCarRide.F_strut_*</code>.</li>
<li><code>P_load = c_eq R_load / (R_int + R_load) z'&sup2;</code>, <code>P_int</code> likewise with
<code>R_int</code>; <code>E_load</code>, <code>E_int</code> their integrals.</li>
</ul>
<p>Over a step each input follows the polynomial of its value and its input derivatives (orders 1
and 2; none: held), so <code>E_load</code> and <code>E_int</code> are the exact integrals of
<code>z'(t)&sup2;</code> for such inputs, and the inputs are at the polynomial's end value after the
step. <code>R_load</code> is held. The force follows the inputs at once (direct feedthrough): a
co-simulation loop through a vehicle model is algebraic in <code>a_top</code>, <code>a_bottom</code>,
which a master breaks by using the vehicle's accelerations of the previous step (or an
extrapolation).</p>
<p>Connect <code>x_top</code>, <code>v_top</code>, <code>a_top</code> to
<code>FullCarRide.x_body_*</code>, <code>v_body_*</code>, <code>a_body_*</code>;
<code>x_bottom</code>, <code>v_bottom</code>, <code>a_bottom</code> to <code>y_hub_*</code>,
<code>v_hub_*</code>, <code>a_hub_*</code>; <code>F_strut</code> to <code>F_strut_*</code>; set the
car's passive <code>k_s_*</code>, <code>c_s_*</code> to 0 (the strut brings its spring).</p>
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_starts_at_table_1() {
        let s = BallScrewStrut::new();
        let by_name = |n: &str| VARIABLES.iter().find(|v| v.name == n).unwrap();
        assert_eq!(by_name("k").start, Some(73320.0));
        // c_eq(490 Ohm) = 69.64 N s/m printed by the paper (two decimals).
        assert!((s.strut.damping() - 69.64).abs() < 0.005);
    }

    #[test]
    fn the_force_has_the_full_car_sign() {
        // Body corner above its equilibrium, hub at rest: the strut is
        // stretched and pulls the hub up (F_strut > 0 in FullCarRide).
        let mut s = BallScrewStrut::new();
        s.strut.top.x = 0.01;
        assert!(s.strut.force() > 0.0);
        assert!((s.strut.force() - 733.2).abs() < 1e-9);
    }
}
