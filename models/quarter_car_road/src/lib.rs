//! QuarterCarRoad as an FMU: the unsprung mass and tyre of a quarter car on a
//! road (flat, a bump, a sine, or ISO 8608 random), driven by the strut force
//! and returning the hub motion. Its own `cdylib`, from the same framework.

#![forbid(unsafe_code)]

use ehsa_physics::harmonic::{HarmonicSystem, LinearForce};
use ehsa_physics::quarter_car::Wheel;
use ehsa_physics::road::Road;
use fmu_framework::variables::Validity::{Finite, NonNegative, Positive};
use fmu_framework::variables::Variability::Continuous;
use fmu_framework::{
    DefaultExperiment, DirectionalDerivative, Field, InputDerivatives, IntegerField, Model, ModelExchange, ModelInfo,
    OutputDerivatives, Row, Step, Variable,
};
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;

fmu_framework::export_fmi2!(QuarterCarRoad);
fmu_framework::export_fmi3!(QuarterCarRoad);

/// What the derivatives need to know of a variable (the tag of its row).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    /// A parameter that acts through the road (derivatives by differences).
    Other,
    Y0,
    V0,
    FStrut,
    YHub,
    VHub,
    AHub,
    RRoad,
    VRoad,
    FTyre,
    XRoad,
}

/// Road kinds of the `road` parameter.
pub const ROAD_FLAT: i32 = 0;
pub const ROAD_BUMP: i32 = 1;
pub const ROAD_SINE: i32 = 2;
pub const ROAD_ISO8608: i32 = 3;

/// A Real parameter: fixed, so setting it rebuilds the road and restarts the run.
macro_rules! param {
    ($field:ident) => {
        Field {
            get: |q| q.settings.$field,
            set: |q, x| {
                q.settings.$field = x;
                q.parameters_changed();
            },
        }
    };
    ($outer:ident . $field:ident) => {
        Field {
            get: |q| q.settings.$outer.$field,
            set: |q, x| {
                q.settings.$outer.$field = x;
                q.parameters_changed();
            },
        }
    };
}

/// An Integer parameter, likewise.
macro_rules! integer_param {
    ($field:ident) => {
        IntegerField {
            get: |q| q.settings.$field,
            set: |q, x| {
                q.settings.$field = x;
                q.parameters_changed();
            },
        }
    };
}

pub static VARIABLES: [Row<QuarterCarRoad>; 25] = {
    let d = Settings::DEFAULT;
    use Tag::*;
    [
        Variable::parameter(
            "m_u",
            "kg",
            d.wheel.m_u,
            Positive,
            param!(wheel.m_u),
            Other,
            "Unsprung mass",
        ),
        Variable::parameter(
            "k_t",
            "N/m",
            d.wheel.k_t,
            Positive,
            param!(wheel.k_t),
            Other,
            "Tyre vertical stiffness",
        ),
        Variable::parameter(
            "c_t",
            "N.s/m",
            d.wheel.c_t,
            NonNegative,
            param!(wheel.c_t),
            Other,
            "Tyre damping (0 for the Zuo-Zhang closed form)",
        ),
        Variable::parameter(
            "speed",
            "m/s",
            d.speed,
            Positive,
            param!(speed),
            Other,
            "Vehicle speed (96 km/h by default)",
        ),
        Variable::integer_parameter(
            "road",
            d.road,
            0,
            3,
            integer_param!(road),
            Other,
            "Road: 0 flat, 1 bump, 2 sine, 3 ISO 8608 random",
        ),
        Variable::integer_parameter(
            "road_class",
            d.road_class,
            0,
            7,
            integer_param!(road_class),
            Other,
            "ISO 8608 class, 0 = A ... 7 = H (Gd(n0) = 16e-6 * 4^class m^3)",
        ),
        Variable::integer_parameter(
            "seed",
            d.seed,
            0,
            i32::MAX,
            integer_param!(seed),
            Other,
            "Seed of the ISO 8608 road's random phases and frequencies",
        ),
        Variable::parameter(
            "bump_height",
            "m",
            d.bump_height,
            Finite,
            param!(bump_height),
            Other,
            "Height of the 1 - cos bump",
        ),
        Variable::parameter(
            "bump_length",
            "m",
            d.bump_length,
            Positive,
            param!(bump_length),
            Other,
            "Length of the bump",
        ),
        Variable::parameter(
            "bump_position",
            "m",
            d.bump_position,
            NonNegative,
            param!(bump_position),
            Other,
            "Distance from the start to the bump",
        ),
        Variable::parameter(
            "sine_amplitude",
            "m",
            d.sine_amplitude,
            Finite,
            param!(sine_amplitude),
            Other,
            "Amplitude of the sine road",
        ),
        Variable::parameter(
            "sine_wavelength",
            "m",
            d.sine_wavelength,
            Positive,
            param!(sine_wavelength),
            Other,
            "Wavelength of the sine road",
        ),
        Variable::parameter(
            "iso_n_min",
            "1/m",
            d.iso_n_min,
            Positive,
            param!(iso_n_min),
            Other,
            "Lowest spatial frequency of the ISO 8608 road, cycles/m",
        ),
        Variable::parameter(
            "iso_n_max",
            "1/m",
            d.iso_n_max,
            Positive,
            param!(iso_n_max),
            Other,
            "Highest spatial frequency of the ISO 8608 road, cycles/m",
        ),
        Variable::integer_parameter(
            "iso_count",
            d.iso_count,
            1,
            100_000,
            integer_param!(iso_count),
            Other,
            "Number of cosines of the ISO 8608 road",
        ),
        Variable::parameter("y0", "m", d.y0, Finite, param!(y0), Y0, "Initial hub displacement"),
        Variable::parameter("v0", "m/s", d.v0, Finite, param!(v0), V0, "Initial hub velocity"),
        Variable::input(
            "F_strut",
            Continuous,
            "N",
            0.0,
            Finite,
            fmu_framework::field!(f_strut),
            FStrut,
            "Force of the suspension strut on the hub, positive up (connect BallScrewEHSA.F_base)",
        ),
        Variable::output(
            "y_hub",
            Continuous,
            "m",
            |q: &QuarterCarRoad| q.y,
            YHub,
            &[],
            "Hub displacement (connect to BallScrewEHSA.y_base)",
        )
        .state(|q, x| q.y = x, 0.01),
        Variable::output(
            "v_hub",
            Continuous,
            "m/s",
            |q: &QuarterCarRoad| q.v,
            VHub,
            &["v_hub"],
            "Hub velocity (connect to BallScrewEHSA.v_base)",
        )
        .state(|q, x| q.v = x, 0.1)
        .derivative_of("y_hub"),
        Variable::output(
            "a_hub",
            Continuous,
            "m/s2",
            |q: &QuarterCarRoad| q.hub_acceleration(),
            AHub,
            &["y_hub", "v_hub", "F_strut"],
            "Hub acceleration (connect to BallScrewEHSA.a_base)",
        )
        .derivative_of("v_hub"),
        Variable::output(
            "r_road",
            Continuous,
            "m",
            |q| q.road_now().0,
            RRoad,
            &[],
            "Road height under the tyre",
        ),
        Variable::output(
            "v_road",
            Continuous,
            "m/s",
            |q| q.road_now().1,
            VRoad,
            &[],
            "Rate of the road height",
        ),
        Variable::output(
            "F_tyre",
            Continuous,
            "N",
            |q| q.tyre_force(),
            FTyre,
            &["y_hub", "v_hub"],
            "Force of the road on the tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)",
        ),
        Variable::output(
            "x_road",
            Continuous,
            "m",
            |q| q.settings.speed * (q.time - q.start_time),
            XRoad,
            &[],
            "Distance travelled",
        ),
    ]
};

/// The parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Settings {
    wheel: Wheel,
    speed: f64,
    road: i32,
    road_class: i32,
    seed: i32,
    bump_height: f64,
    bump_length: f64,
    bump_position: f64,
    sine_amplitude: f64,
    sine_wavelength: f64,
    iso_n_min: f64,
    iso_n_max: f64,
    iso_count: i32,
    y0: f64,
    v0: f64,
}

impl Settings {
    /// The start values: a typical wheel at 96 km/h over a 5-cm bump.
    const DEFAULT: Self = Self {
        wheel: Wheel::TYPICAL,
        speed: 96.0 / 3.6,
        road: ROAD_BUMP,
        road_class: 2,
        seed: 1,
        bump_height: 0.05,
        bump_length: 2.0,
        bump_position: 5.0,
        sine_amplitude: 0.01,
        sine_wavelength: 10.0,
        iso_n_min: 0.011,
        iso_n_max: 2.83,
        iso_count: 500,
        y0: 0.0,
        v0: 0.0,
    };

    fn road(&self) -> Road {
        match self.road {
            ROAD_BUMP => Road::bump(self.bump_height, self.bump_length, self.bump_position, self.speed),
            ROAD_SINE => Road::sine(self.sine_amplitude, self.sine_wavelength, self.speed),
            ROAD_ISO8608 => Road::iso8608(
                self.road_class as u32,
                self.speed,
                self.seed as u64,
                self.iso_n_min,
                self.iso_n_max,
                self.iso_count as usize,
            ),
            _ => Road::flat(),
        }
    }
}

/// The QuarterCarRoad FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct QuarterCarRoad {
    settings: Settings,
    f_strut: f64,
    f_rate: f64,
    y: f64,
    v: f64,
    time: f64,
    start_time: f64,
    /// Built from the settings on first use (not serialized: derived).
    #[serde(skip)]
    system: OnceCell<HarmonicSystem>,
}

impl QuarterCarRoad {
    fn system(&self) -> &HarmonicSystem {
        self.system
            .get_or_init(|| HarmonicSystem::new(&self.settings.wheel.matrices(), self.settings.road()))
    }

    /// Parameters are fixed: the road is rebuilt and the run restarts from them.
    fn parameters_changed(&mut self) {
        self.system = OnceCell::new();
        self.start(self.start_time);
    }

    fn road_now(&self) -> (f64, f64) {
        self.system().road().at(self.time)
    }

    fn hub_acceleration(&self) -> f64 {
        let w = self.settings.wheel;
        let (r, rd) = self.road_now();
        (self.f_strut - w.k_t * (self.y - r) - w.c_t * (self.v - rd)) / w.m_u
    }

    fn tyre_force(&self) -> f64 {
        let w = self.settings.wheel;
        let (r, rd) = self.road_now();
        w.k_t * (r - self.y) + w.c_t * (rd - self.v)
    }

    fn check_input_derivative(&self, _var: &Row<Self>, _order: usize, _value: f64) -> Result<(), String> {
        Ok(())
    }

    fn set_input_derivative(&mut self, var: &Row<Self>, _order: usize, value: f64) {
        if var.tag == Tag::FStrut {
            self.f_rate = value;
        }
    }

    fn output_derivative(&self, var: &Row<Self>, _order: usize) -> f64 {
        let w = self.settings.wheel;
        let road = self.system().road();
        let (_, rd) = road.at(self.time);
        let rdd = road.acceleration(self.time);
        let a = self.hub_acceleration();
        match var.tag {
            Tag::YHub => self.v,
            Tag::VHub => a,
            Tag::AHub => (self.f_rate - w.k_t * (self.v - rd) - w.c_t * (a - rdd)) / w.m_u,
            Tag::RRoad => rd,
            Tag::VRoad => rdd,
            Tag::FTyre => w.k_t * (rd - self.v) + w.c_t * (rdd - a),
            Tag::XRoad => self.settings.speed,
            _ => 0.0,
        }
    }

    fn directional_derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) {
        // Every output is affine in the input F_strut and the initial state,
        // and a_hub = (F - k_t (y - r) - c_t (v - r')) / m_u: exact partials
        // for those; other parameters act through the road and are taken by
        // central differences of a rebuilt model (relative step 1e-6).
        let table = Self::variables();
        for (unknown, value) in unknowns.iter().zip(out.iter_mut()) {
            *value = knowns
                .iter()
                .zip(seed)
                .map(|(known, s)| s * self.partial(&table[*unknown as usize], &table[*known as usize]))
                .sum();
        }
    }

    fn partial(&self, unknown: &Row<Self>, known: &Row<Self>) -> f64 {
        use Tag::*;
        let w = self.settings.wheel;
        match (unknown.tag, known.tag) {
            (AHub, FStrut) => 1.0 / w.m_u,
            (_, FStrut) => 0.0,
            // A state acts as its initial value does at the start.
            (YHub, Y0 | YHub) | (VHub, V0 | VHub) => 1.0,
            (AHub, Y0 | YHub) => -w.k_t / w.m_u,
            (FTyre, Y0 | YHub) => -w.k_t,
            (AHub, V0 | VHub) => -w.c_t / w.m_u,
            (FTyre, V0 | VHub) => -w.c_t,
            (YHub | VHub, _) | (_, YHub | VHub) => 0.0,
            _ => {
                let fmu_framework::Access::Real { set: Some(set), .. } = known.access else {
                    return 0.0;
                };
                let x = known.value(self);
                let h = 1e-6 * x.abs().max(1e-3);
                let shifted = |dx: f64| {
                    let mut m = self.clone();
                    set(&mut m, x + dx);
                    m.time = self.time;
                    m.y = self.y;
                    m.v = self.v;
                    unknown.value(&m)
                };
                (shifted(h) - shifted(-h)) / (2.0 * h)
            }
        }
    }
}

impl Model for QuarterCarRoad {
    type Tag = Tag;

    const INFO: ModelInfo = ModelInfo {
        model_name: "QuarterCarRoad",
        model_identifier: "QuarterCarRoad",
        description: "Unsprung mass and tyre of a quarter car on a road (flat, bump, sine or ISO 8608 random), driven by the suspension force; integrated exactly",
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
            settings: Settings::DEFAULT,
            f_strut: 0.0,
            f_rate: 0.0,
            y: 0.0,
            v: 0.0,
            time: 0.0,
            start_time: 0.0,
            system: OnceCell::new(),
        }
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let (n_min, n_max) = (self.settings.iso_n_min, self.settings.iso_n_max);
        if self.settings.road == ROAD_ISO8608 && n_min >= n_max {
            return Err(format!("iso_n_min = {n_min} must be below iso_n_max = {n_max}"));
        }
        let _ = self.system();
        Ok(())
    }

    fn start(&mut self, start_time: f64) {
        self.start_time = start_time;
        self.time = start_time;
        self.y = self.settings.y0;
        self.v = self.settings.v0;
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn do_step(&mut self, time: f64, step: f64) -> Step {
        self.system();
        let force = LinearForce {
            f0: self.f_strut,
            f1: self.f_rate,
            t0: time,
        };
        // A state on the stack: HarmonicSystem::step_slice allocates nothing.
        let mut x = [self.y, self.v];
        self.system
            .get_mut()
            .expect("built above")
            .step_slice(&mut x, time, step, force);
        self.y = x[0];
        self.v = x[1];
        self.f_strut += self.f_rate * step;
        self.f_rate = 0.0;
        self.time = time + step;
        Step::Ok
    }

    fn check_state(&self) -> Result<(), String> {
        let finite = [self.f_strut, self.f_rate, self.y, self.v, self.time, self.start_time]
            .iter()
            .all(|x| x.is_finite());
        if !finite || self.time < self.start_time {
            return Err("the state holds a non-finite number or a time before its start".into());
        }
        if self.settings.road == ROAD_ISO8608 && self.settings.iso_n_min >= self.settings.iso_n_max {
            return Err("the state's ISO 8608 band is empty".into());
        }
        Ok(())
    }

    const INPUT_DERIVATIVES: Option<InputDerivatives<Self>> = Some(InputDerivatives {
        max_order: 1,
        check: Self::check_input_derivative,
        set: Self::set_input_derivative,
    });
    const OUTPUT_DERIVATIVES: Option<OutputDerivatives<Self>> = Some(OutputDerivatives {
        max_order: 1,
        get: |m, var, order| m.output_derivative(var, order),
    });
    const DIRECTIONAL_DERIVATIVE: Option<DirectionalDerivative<Self>> =
        Some(|m, unknowns, knowns, seed, out| m.directional_derivative(unknowns, knowns, seed, out));
    // The bump's edges are where the road's curvature jumps: time events,
    // so that a solver steps onto them rather than across.
    const MODEL_EXCHANGE: Option<ModelExchange<Self>> = Some(ModelExchange::new(
        |q, t| q.time = t,
        |q| q.system().road().next_edge(q.time, f64::INFINITY),
    ));
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION: &str = r#"
<h2>Model</h2>
<p>The unsprung mass <code>m_u</code> of a quarter car on its tyre (<code>k_t</code>, <code>c_t</code>)
rolling at <code>speed</code> over a road <code>r(x)</code>:
<code>m_u y'' = F_strut - k_t (y - r) - c_t (y' - r')</code>. Couple it with BallScrewEHSA
(<code>A = 0</code>): <code>y_hub, v_hub, a_hub</code> to <code>y_base, v_base, a_base</code>, and
<code>F_base</code> to <code>F_strut</code>.</p>
<h3>Roads</h3>
<ul>
<li>0: flat. 1: a <code>1 - cos</code> bump (<code>bump_height</code>, <code>bump_length</code>, at <code>bump_position</code>).
2: <code>sine_amplitude sin(2 pi x / sine_wavelength)</code>.</li>
<li>3: ISO 8608 random road of class A-H (<code>road_class</code> 0-7), waviness 2,
<code>Gd(n) = 16e-6 4^class (n / 0.1)^-2</code> m^3, by harmonic superposition of <code>iso_count</code>
cosines over <code>iso_n_min..iso_n_max</code> cycles/m, one per band of equal width at a random
frequency inside it, with random phase, from <code>seed</code> (SplitMix64): the same road on every
platform and at any communication step.</li>
</ul>
<h3>Integration</h3>
<p>Exact: the response is the sum of each road cosine's particular solution, the particular
solution of the strut force (linear over a step when its derivative is given with
<code>fmi2SetRealInputDerivatives</code>, else held), and a homogeneous part carried by the
matrix exponential; bump edges are breakpoints. In Model Exchange the states are
<code>y_hub</code> and <code>v_hub</code>, and the bump edges are time events
(<code>nextEventTime</code> of <code>fmi2NewDiscreteStates</code>).</p>
"#;
