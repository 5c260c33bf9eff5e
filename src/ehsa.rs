//! The BS-EHSA as an FMU: its variable table and the glue from the framework
//! to the physics. Everything model-specific of the FMU is in this file.

use crate::fmi::variables::Validity::{Finite, Fraction, NonNegative, Positive};
use crate::fmi::variables::Variability::{Continuous, Discrete};
use crate::fmi::{DefaultExperiment, Model, ModelInfo, Variable, xml};
use crate::physics::{
    Dual, Harvester, Input, Inputs, MAX_INPUT_DERIVATIVE_ORDER, Param, Params, Point, Quantity, Scalar, evaluate,
};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Where a variable of the table lives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Slot {
    Param(Param),
    Input(Input),
    Quantity(Quantity),
}

use Slot::{Input as In, Param as P, Quantity as Q};

const R_LOAD: Slot = In(Input::RLoad);
const Y_BASE: Slot = In(Input::YBase);
const V_BASE: Slot = In(Input::VBase);
const A_BASE: Slot = In(Input::ABase);

/// The variable table: names, value references (the row index), units,
/// start values, checks and dependencies. Start values are Table 1 of the
/// paper with the hard spring and its headline case.
pub static VARIABLES: [Variable<Slot>; 41] = {
    let p = Params::PAPER;
    let u = Inputs::PAPER;
    [
        Variable::parameter("m", P(Param::M), "kg", p.m, Positive, "Sprung mass"),
        Variable::parameter(
            "k",
            P(Param::K),
            "N/m",
            p.k,
            NonNegative,
            "Total spring constant (Table 1: soft 10795, hard 73320)",
        ),
        Variable::parameter(
            "k_t",
            P(Param::KT),
            "N.m/A",
            p.k_t,
            NonNegative,
            "Torque constant of the DC motor",
        ),
        Variable::parameter(
            "k_e",
            P(Param::KE),
            "V.s/rad",
            p.k_e,
            NonNegative,
            "Back-EMF coefficient of the DC motor",
        ),
        Variable::parameter(
            "R_int",
            P(Param::RInt),
            "Ohm",
            p.r_int,
            Positive,
            "Internal resistance of the DC motor",
        ),
        Variable::parameter(
            "J_m",
            P(Param::JM),
            "kg.m2",
            p.j_m,
            NonNegative,
            "Rotor inertia of the DC motor",
        ),
        Variable::parameter(
            "J_g",
            P(Param::JG),
            "kg.m2",
            p.j_g,
            NonNegative,
            "Rotor inertia of the gearhead",
        ),
        Variable::parameter(
            "J_b",
            P(Param::JB),
            "kg.m2",
            p.j_b,
            NonNegative,
            "Rotor inertia of the ball screw",
        ),
        Variable::parameter("k_g", P(Param::KG), "1", p.k_g, Positive, "Gear ratio of the gearhead"),
        Variable::parameter(
            "eta_g",
            P(Param::EtaG),
            "1",
            p.eta_g,
            Fraction,
            "Efficiency of the gearhead, in (0, 1]",
        ),
        Variable::parameter(
            "lead",
            P(Param::Lead),
            "m",
            p.lead,
            Positive,
            "Lead of the ball screw per revolution (d = lead / 2 pi)",
        ),
        Variable::parameter(
            "eta_b",
            P(Param::EtaB),
            "1",
            p.eta_b,
            Fraction,
            "Efficiency of the ball screw, in (0, 1]",
        ),
        Variable::parameter(
            "A",
            P(Param::Amplitude),
            "m",
            p.amplitude,
            Finite,
            "Amplitude of the internal sinusoidal base motion A sin(2 pi f t); 0 to drive the base from the inputs only",
        ),
        Variable::parameter(
            "f",
            P(Param::Frequency),
            "Hz",
            p.frequency,
            NonNegative,
            "Frequency of the internal sinusoidal base motion",
        ),
        Variable::parameter(
            "z0",
            P(Param::Z0),
            "m",
            p.z0,
            Finite,
            "Initial stroke (body minus base, from static equilibrium)",
        ),
        Variable::parameter("v0", P(Param::V0), "m/s", p.v0, Finite, "Initial stroke velocity"),
        Variable::input(
            "R_load",
            R_LOAD,
            Discrete,
            "Ohm",
            u.r_load,
            NonNegative,
            "External load resistance; may change between steps, held over a step",
        ),
        Variable::input(
            "y_base",
            Y_BASE,
            Continuous,
            "m",
            u.y_base,
            Finite,
            "External base (wheel hub) displacement, added to the internal sine",
        ),
        Variable::input(
            "v_base",
            V_BASE,
            Continuous,
            "m/s",
            u.v_base,
            Finite,
            "External base velocity, added to the internal sine's",
        ),
        Variable::input(
            "a_base",
            A_BASE,
            Continuous,
            "m/s2",
            u.a_base,
            Finite,
            "External base acceleration, added to the internal sine's; drives the dynamics",
        ),
        Variable::output(
            "z",
            Q(Quantity::Z),
            Continuous,
            "m",
            &[],
            "Stroke: body displacement relative to the base",
        ),
        Variable::output("v", Q(Quantity::V), Continuous, "m/s", &[], "Stroke velocity"),
        Variable::output(
            "a",
            Q(Quantity::A),
            Continuous,
            "m/s2",
            &[R_LOAD, A_BASE],
            "Stroke acceleration",
        ),
        Variable::output(
            "x_body",
            Q(Quantity::XBody),
            Continuous,
            "m",
            &[Y_BASE],
            "Absolute body displacement, base plus stroke",
        ),
        Variable::output(
            "v_body",
            Q(Quantity::VBody),
            Continuous,
            "m/s",
            &[V_BASE],
            "Absolute body velocity",
        ),
        Variable::output(
            "a_body",
            Q(Quantity::ABody),
            Continuous,
            "m/s2",
            &[R_LOAD, A_BASE],
            "Absolute body acceleration",
        ),
        Variable::output(
            "theta_dot",
            Q(Quantity::ThetaDot),
            Continuous,
            "rad/s",
            &[],
            "Generator shaft speed, v / (d eta_b) (Eq. 4)",
        ),
        Variable::output(
            "V_emf",
            Q(Quantity::VEmf),
            Continuous,
            "V",
            &[],
            "Back-EMF, k_e k_g eta_g theta_dot (Eq. 2)",
        ),
        Variable::output(
            "I",
            Q(Quantity::Current),
            Continuous,
            "A",
            &[R_LOAD],
            "Current, V_emf / (R_int + R_load) (Eq. 1)",
        ),
        Variable::output(
            "V_load",
            Q(Quantity::VLoad),
            Continuous,
            "V",
            &[R_LOAD],
            "Voltage across the load, I R_load",
        ),
        Variable::output(
            "F_b",
            Q(Quantity::FB),
            Continuous,
            "N",
            &[R_LOAD, A_BASE],
            "Ball-screw force, c_eq v + (m_eq - m) a (Eq. 5)",
        ),
        Variable::output(
            "F_base",
            Q(Quantity::FBase),
            Continuous,
            "N",
            &[R_LOAD, A_BASE],
            "Force of the strut (spring and ball screw) on the base, k z + F_b, positive in tension (pulls the base towards the body); equals -m a_body",
        ),
        Variable::output(
            "P_load",
            Q(Quantity::PLoad),
            Continuous,
            "W",
            &[R_LOAD],
            "Power into the load, I^2 R_load (Eq. 9 corrected)",
        ),
        Variable::output(
            "P_int",
            Q(Quantity::PInt),
            Continuous,
            "W",
            &[R_LOAD],
            "Power lost in the internal resistance, I^2 R_int",
        ),
        Variable::output(
            "E_load",
            Q(Quantity::ELoad),
            Continuous,
            "J",
            &[],
            "Energy delivered to the load since the start, integrated exactly",
        ),
        Variable::output(
            "E_int",
            Q(Quantity::EInt),
            Continuous,
            "J",
            &[],
            "Energy lost in the internal resistance since the start",
        ),
        Variable::output(
            "P_avg",
            Q(Quantity::PAvg),
            Continuous,
            "W",
            &[],
            "Mean load power since the start, E_load / elapsed time (0 at the start)",
        ),
        Variable::output(
            "c_eq",
            Q(Quantity::CEq),
            Discrete,
            "N.s/m",
            &[R_LOAD],
            "Equivalent damping (Eq. 8)",
        ),
        Variable::calculated(
            "m_eq",
            Q(Quantity::MEq),
            "kg",
            "Equivalent mass, m plus the inertance of the rotating parts (Eq. 7)",
        ),
        Variable::calculated(
            "omega_n",
            Q(Quantity::OmegaN),
            "rad/s",
            "Undamped natural pulsation sqrt(k / m_eq)",
        ),
        Variable::calculated(
            "f_n",
            Q(Quantity::FN),
            "Hz",
            "Undamped natural frequency omega_n / (2 pi)",
        ),
    ]
};

/// The BS-EHSA FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct BallScrewEhsa {
    harvester: Harvester,
}

impl BallScrewEhsa {
    pub fn harvester(&self) -> &Harvester {
        &self.harvester
    }
}

impl Model for BallScrewEhsa {
    type Slot = Slot;

    const INFO: ModelInfo = ModelInfo {
        model_name: "BallScrewEHSA",
        model_identifier: "BallScrewEHSA",
        description: "Ball-screw energy-harvesting shock absorber (1-DOF quarter car with a ball screw, gearhead and DC generator on a resistive load), integrated exactly",
        author: "BS-EHSA project",
        version: env!("CARGO_PKG_VERSION"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            tolerance: 1e-10,
            step_size: 1e-3,
        },
        max_output_derivative_order: 1,
        max_input_derivative_order: MAX_INPUT_DERIVATIVE_ORDER,
    };

    fn guid() -> &'static str {
        static GUID: OnceLock<String> = OnceLock::new();
        GUID.get_or_init(xml::guid::<Self>)
    }

    fn variables() -> &'static [Variable<Slot>] {
        &VARIABLES
    }

    fn new() -> Self {
        Self {
            harvester: Harvester::new(Params::PAPER, Inputs::PAPER, 0.0),
        }
    }

    fn get_real(&self, slot: Slot) -> f64 {
        match slot {
            P(p) => self.harvester.params.get(p),
            In(i) => self.harvester.inputs.get(i),
            Q(q) => self.harvester.quantity(q),
        }
    }

    fn get_reals(&self, slots: &mut dyn Iterator<Item = Slot>, out: &mut [f64]) {
        let q = self.harvester.quantities();
        for (slot, value) in slots.zip(out) {
            *value = match slot {
                Q(id) => q[id as usize],
                other => self.get_real(other),
            };
        }
    }

    fn set_real(&mut self, slot: Slot, value: f64) {
        match slot {
            P(p) => {
                *self.harvester.params.get_mut(p) = value;
                // Parameters are fixed: set before the run, so the initial
                // state follows z0 and v0.
                let start = self.harvester.start_time;
                self.harvester.restart(start);
            }
            In(i) => *self.harvester.inputs.get_mut(i) = value,
            Q(_) => {}
        }
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn start(&mut self, start_time: f64) {
        self.harvester.restart(start_time);
    }

    fn time(&self) -> f64 {
        self.harvester.time
    }

    fn do_step(&mut self, time: f64, step: f64) -> Result<(), String> {
        self.harvester.time = time;
        self.harvester.step(step);
        Ok(())
    }

    fn set_input_derivative(&mut self, slot: Slot, order: usize, value: f64) -> Result<(), String> {
        match slot {
            R_LOAD if value != 0.0 => Err(format!(
                "R_load is held constant over a step: its derivative of order {order} must be 0, not {value}"
            )),
            In(i) => {
                self.harvester.input_rates.get_mut(i)[order - 1] = value;
                Ok(())
            }
            other => Err(format!("{other:?} is not an input")),
        }
    }

    fn output_derivative(&self, slot: Slot, _order: usize) -> f64 {
        match slot {
            Q(q) => self.harvester.quantity_rates()[q as usize],
            _ => 0.0,
        }
    }

    fn directional_derivative(&self, unknowns: &[Slot], knowns: &[Slot], seed: &[f64], out: &mut [f64]) {
        // One forward-mode pass: every known carries its seed.
        let seed_of = |slot: Slot| {
            knowns
                .iter()
                .zip(seed)
                .filter(|(k, _)| **k == slot)
                .map(|(_, s)| s)
                .sum::<f64>()
        };
        let h = &self.harvester;
        let params = h.params.map(|id, x| Dual::new(x, seed_of(P(id))));
        let inputs = h.inputs.map(|id, x| Dual::new(x, seed_of(In(id))));
        // The state depends on z0 and v0 only before the first step, which is
        // the only time the framework lets parameters be knowns.
        let at = Point {
            time: h.time,
            elapsed: h.time - h.start_time,
            z: Dual::new(h.z, seed_of(P(Param::Z0))),
            v: Dual::new(h.v, seed_of(P(Param::V0))),
            e_load: Dual::constant(h.e_load),
            e_int: Dual::constant(h.e_int),
        };
        let q = evaluate(&params, &inputs, &at);
        for (slot, value) in unknowns.iter().zip(out) {
            *value = match slot {
                Q(id) => q[*id as usize].du,
                _ => 0.0,
            };
        }
    }

    fn check_state(&self) -> Result<(), String> {
        let h = &self.harvester;
        let finite = [h.time, h.start_time, h.z, h.v, h.e_load, h.e_int]
            .into_iter()
            .chain(Input::ALL.into_iter().flat_map(|i| h.input_rates.get(i)))
            .all(f64::is_finite);
        if !finite {
            return Err("the state holds a non-finite number".into());
        }
        if h.e_load < 0.0 || h.e_int < 0.0 || h.time < h.start_time {
            return Err("the state has negative energy or a time before its start".into());
        }
        Ok(())
    }
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION: &str = r#"
<h2>Model</h2>
<p>After <i>Parametric Study of a Ball-Screw Energy Harvester Shock Absorber</i>: a sprung mass
<code>m</code> on a spring <code>k</code> in parallel with a ball screw (lead <code>l</code>,
<code>d = l / 2&pi;</code>, efficiency <code>&eta;_b</code>) that drives a DC generator
(<code>k_t</code>, <code>k_e</code>, <code>R_int</code>, rotor <code>J_m</code>) through a gearhead
(<code>k_g</code>, <code>&eta;_g</code>, <code>J_g</code>) into a load resistance <code>R_load</code>.
The base moves by <code>y = A sin(2&pi; f t) + y_base</code>.</p>
<ul>
<li>Stroke <code>z = x_body - y</code>: <code>m_eq z'' + c_eq z' + k z = -m y''</code> (Eq. 6 in general form)</li>
<li><code>m_eq = m + (J_m k_g&sup2; &eta;_g&sup2; + J_g + J_b) / (d&sup2; &eta;_b&sup2;)</code> (Eq. 7)</li>
<li><code>c_eq = k_e k_t k_g&sup2; &eta;_g&sup2; / ((R_int + R_load) d&sup2; &eta;_b&sup2;)</code> (Eq. 8)</li>
<li><code>theta_dot = z' / (d &eta;_b)</code>, <code>V_emf = k_e k_g &eta;_g theta_dot</code>,
<code>I = V_emf / (R_int + R_load)</code>, <code>P_load = I&sup2; R_load</code> (Eqs. 1, 2, 4)</li>
<li><code>F_b = c_eq z' + (m_eq - m) z''</code> (Eq. 5); <code>F_base = k z + F_b = -m x_body''</code></li>
</ul>
<h3>Where the printed paper is corrected</h3>
<ul>
<li>Eq. 9 prints <code>z&sup2;</code>: it is the stroke velocity squared.</li>
<li>Eq. 9 drops <code>&eta;_g&sup2;</code>: kept, as Eq. 2 requires, so that
<code>P_load = c_eq R_load / (R_int + R_load) z'&sup2;</code> (with <code>k_t = k_e</code>).</li>
<li>"internal resistance equal to 490 &Omega;" means the load resistance.</li>
<li>Fig. 3's powers are means over 0-20 s from rest (<code>P_avg</code> at 20 s), not steady-state means.</li>
</ul>
<h3>Integration</h3>
<p>Each communication step is the matrix exponential of the model augmented with the sine's
two states and a quadratic polynomial of the external base acceleration (its value and the
derivatives given by <code>fmi2SetRealInputDerivatives</code>); the load energy is integrated with
Van Loan's block exponential. Results are exact at any step size, to rounding. Gravity is left
out: <code>z</code> is measured from static equilibrium.</p>
<h3>Using it</h3>
<p>With the start values this is the paper's headline case (hard spring, 24 kg, 10 mm at 6.81 Hz,
490 &Omega;). Set <code>A = 0</code> and drive <code>y_base</code>, <code>v_base</code>,
<code>a_base</code> from a vehicle model to use it as a suspension strut; <code>F_base</code>
is the force it returns to the wheel.</p>
"#;
