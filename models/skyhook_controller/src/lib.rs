//! SkyhookController: the load resistance that makes a BS-EHSA a semi-active
//! skyhook damper. A skyhook damper would push the body with `-c_sky
//! x_body'` (a damper to a fixed "sky"); a passive damper between body and
//! hub gives `-c z'` (z the stroke). Where the two have the same sign
//! (`x_body' z' > 0`, the skyhook force dissipative in the strut) the strut
//! realises it with `c_des = c_sky x_body' / z'`; elsewhere it can only
//! remove its damping, and the least damping the harvester has is at
//! `R_max`. The harvester's damping is `c_eq = K / (R_int + R_load)`, so the
//! load is `R_load = K / c_des - R_int`, clipped to `[R_min, R_max]`.
//! One instance per corner; no states.

#![forbid(unsafe_code)]

use fmu_framework::variables::Validity::{Finite, NonNegative, Positive};
use fmu_framework::variables::Variability::{Continuous, Discrete};
use fmu_framework::{DefaultExperiment, Field, Model, ModelInfo, Row, Step, Variable, field};
use serde::{Deserialize, Serialize};

fmu_framework::export_fmi2!(SkyhookController);
fmu_framework::export_fmi3!(SkyhookController);

/// A parameter; the controller has no state, so nothing restarts.
macro_rules! param {
    ($field:ident) => {
        Field {
            get: |s| s.$field,
            set: |s, x| s.$field = x,
        }
    };
}

pub static VARIABLES: [Row<SkyhookController>; 10] = {
    let d = SkyhookController::DEFAULT;
    [
        Variable::parameter(
            "c_sky",
            "N.s/m",
            d.c_sky,
            NonNegative,
            param!(c_sky),
            (),
            "Skyhook damping coefficient: the body force sought is -c_sky v_body",
        ),
        Variable::parameter(
            "K",
            "N.s.Ohm/m",
            d.k,
            Positive,
            param!(k),
            (),
            "The harvester's c_eq (R_int + R_load), constant in R_load: k_e k_t k_g^2 eta_g^2 / (d eta_b)^2 (Eq. 8; 34836 for Table 1)",
        ),
        Variable::parameter(
            "R_int",
            "Ohm",
            d.r_int,
            NonNegative,
            param!(r_int),
            (),
            "The harvester's internal resistance",
        ),
        Variable::parameter(
            "R_min",
            "Ohm",
            d.r_min,
            NonNegative,
            param!(r_min),
            (),
            "Smallest load resistance (most damping)",
        ),
        Variable::parameter(
            "R_max",
            "Ohm",
            d.r_max,
            NonNegative,
            param!(r_max),
            (),
            "Largest load resistance (least damping); used where the skyhook force is not dissipative",
        ),
        Variable::input(
            "v_body",
            Continuous,
            "m/s",
            0.0,
            Finite,
            field!(v_body),
            (),
            "Absolute velocity of the body corner above the strut (FullCarRide.v_body_*)",
        ),
        Variable::input(
            "v_stroke",
            Continuous,
            "m/s",
            0.0,
            Finite,
            field!(v_stroke),
            (),
            "Stroke velocity, body minus hub (the harvester's v, or FullCarRide.v_stroke_*)",
        ),
        Variable::output(
            "R_load",
            Discrete,
            "Ohm",
            |s| s.r_load(),
            (),
            &["v_body", "v_stroke"],
            "Load resistance for the harvester (connect to BallScrewEHSA.R_load), held over the next step",
        ),
        Variable::output(
            "c_des",
            Discrete,
            "N.s/m",
            |s| s.desired_damping(),
            (),
            &["v_body", "v_stroke"],
            "Damping the skyhook law asks for, c_sky v_body / v_stroke where dissipative, else 0",
        ),
        Variable::output(
            "c_strut",
            Discrete,
            "N.s/m",
            |s| s.k / (s.r_int + s.r_load()),
            (),
            &["v_body", "v_stroke"],
            "Damping the harvester gives at R_load, K / (R_int + R_load)",
        ),
    ]
};

/// The SkyhookController FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SkyhookController {
    c_sky: f64,
    k: f64,
    r_int: f64,
    r_min: f64,
    r_max: f64,
    v_body: f64,
    v_stroke: f64,
    time: f64,
}

impl SkyhookController {
    /// Table 1's harvester (K = 1724.55 N s/m at R_int + R_load = 20.2 Ohm,
    /// model notes Sect. 2) over the paper's load range 10-490 Ohm, with a
    /// skyhook coefficient that its damping range covers (69.6-1724.5 N s/m).
    pub const DEFAULT: Self = Self {
        c_sky: 1500.0,
        k: 34_835.86,
        r_int: 10.2,
        r_min: 10.0,
        r_max: 490.0,
        v_body: 0.0,
        v_stroke: 0.0,
        time: 0.0,
    };

    /// `c_sky v_body / v_stroke` where the skyhook force is dissipative in
    /// the strut (`v_body v_stroke > 0`), else 0.
    pub fn desired_damping(&self) -> f64 {
        if self.v_body * self.v_stroke > 0.0 {
            self.c_sky * self.v_body / self.v_stroke
        } else {
            0.0
        }
    }

    /// `K / c_des - R_int` clipped to `[R_min, R_max]` (`R_max` for `c_des =
    /// 0`, where `K / c_des` is infinite).
    pub fn r_load(&self) -> f64 {
        let c = self.desired_damping();
        let r = if c > 0.0 {
            self.k / c - self.r_int
        } else {
            f64::INFINITY
        };
        r.clamp(self.r_min, self.r_max.max(self.r_min))
    }
}

impl Model for SkyhookController {
    type Tag = ();

    const INFO: ModelInfo = ModelInfo {
        model_name: "SkyhookController",
        model_identifier: "SkyhookController",
        description: "Semi-active skyhook control of a BS-EHSA: the load resistance that realises the skyhook damping where it is dissipative",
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
        Self::DEFAULT
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        if self.r_min > self.r_max {
            return Err(format!("R_min = {} must not exceed R_max = {}", self.r_min, self.r_max));
        }
        Ok(())
    }

    fn start(&mut self, start_time: f64) {
        self.time = start_time;
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn do_step(&mut self, time: f64, step: f64) -> Step {
        // Stateless: the output follows the inputs at every communication point.
        self.time = time + step;
        Step::Ok
    }

    fn check_state(&self) -> Result<(), String> {
        if self.time.is_finite() && self.r_min <= self.r_max {
            Ok(())
        } else {
            Err("the state holds a non-finite time or R_min above R_max".into())
        }
    }
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION: &str = r#"
<h2>Model</h2>
<p>One instance per strut. The skyhook law asks for the body force <code>-c_sky v_body</code>; a
damper in the strut gives <code>-c v_stroke</code>. Where the two agree in sign
(<code>v_body v_stroke &gt; 0</code>) the harvester realises it with
<code>c_des = c_sky v_body / v_stroke</code>, else it should not damp at all
(<code>c_des = 0</code>). The harvester's damping is <code>c_eq = K / (R_int + R_load)</code>
(Eq. 8 of the paper: <code>K = k_e k_t k_g^2 eta_g^2 / (d eta_b)^2</code>, 34836 N s Ohm/m for
Table 1), so <code>R_load = K / c_des - R_int</code>, clipped to <code>[R_min, R_max]</code>
(<code>R_max</code> for <code>c_des = 0</code>).</p>
<h3>Parameters</h3>
<ul>
<li><code>c_sky</code>: skyhook coefficient, N s/m (1500).</li>
<li><code>K</code>: the harvester constant <code>c_eq (R_int + R_load)</code>; set it from the
harvester's parameters.</li>
<li><code>R_int</code>: the harvester's internal resistance (10.2 Ohm).</li>
<li><code>R_min</code>, <code>R_max</code>: the load range (10 and 490 Ohm, the paper's).</li>
</ul>
<p>Connect <code>v_body</code> to <code>FullCarRide.v_body_*</code>, <code>v_stroke</code> to the
harvester's <code>v</code> (or <code>FullCarRide.v_stroke_*</code>) and <code>R_load</code> to
<code>BallScrewEHSA.R_load</code>. The outputs follow the inputs at once (direct feedthrough) and
are held by the harvester over its step.</p>
"#;

#[cfg(test)]
mod tests {
    use super::*;

    fn at(v_body: f64, v_stroke: f64) -> SkyhookController {
        SkyhookController {
            v_body,
            v_stroke,
            ..SkyhookController::DEFAULT
        }
    }

    #[test]
    fn k_is_table_1s_harvester_constant() {
        // c_eq (R_int + R_load) from the physics crate at two loads.
        let p = ehsa_physics::Params::PAPER;
        for r in [10.0, 490.0] {
            let k = p.damping(r) * (p.r_int + r);
            assert!((k / SkyhookController::DEFAULT.k - 1.0).abs() < 1e-6, "{k}");
        }
    }

    #[test]
    fn the_load_realises_the_skyhook_damping_inside_the_range() {
        // v_body = 0.2, v_stroke = 0.4: c_des = 750 N s/m, R = K / 750 - R_int
        // = 36.245 Ohm, and the harvester at that load damps with 750.
        let s = at(0.2, 0.4);
        assert_eq!(s.desired_damping(), 750.0);
        let r = s.r_load();
        assert!((r - (34_835.86 / 750.0 - 10.2)).abs() < 1e-12);
        assert!((s.k / (s.r_int + r) - 750.0).abs() < 1e-9);
    }

    #[test]
    fn clipping_and_the_non_dissipative_half() {
        // Opposite signs, or no stroke motion: no damping wanted, R_max.
        for (vb, vs) in [(0.2, -0.1), (-0.3, 0.5), (0.0, 0.3), (0.3, 0.0), (0.0, 0.0)] {
            assert_eq!(at(vb, vs).r_load(), 490.0, "{vb} {vs}");
        }
        // Too much damping wanted (slow stroke): R_min; too little: R_max.
        assert_eq!(at(1.0, 0.01).r_load(), 10.0);
        assert_eq!(at(-0.001, -1.0).r_load(), 490.0);
    }
}
