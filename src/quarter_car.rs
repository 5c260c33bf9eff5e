//! QuarterCarRoad as an FMU: the unsprung mass and tyre of a quarter car on a
//! road (flat, a bump, a sine, or ISO 8608 random), driven by the strut force
//! and returning the hub motion. Built as its own cdylib
//! (`examples/quarter_car_road.rs`) from the same framework.

use crate::fmi::variables::Validity::{Finite, NonNegative, Positive};
use crate::fmi::variables::Variability::Continuous;
use crate::fmi::{DefaultExperiment, Model, ModelInfo, Variable, xml};
use crate::physics::harmonic::{HarmonicSystem, LinearForce};
use crate::physics::quarter_car::Wheel;
use crate::physics::road::Road;
use nalgebra::DVector;
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;
use std::sync::OnceLock;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    MU,
    KT,
    CT,
    Speed,
    RoadKind,
    RoadClass,
    Seed,
    BumpHeight,
    BumpLength,
    BumpPosition,
    SineAmplitude,
    SineWavelength,
    IsoNMin,
    IsoNMax,
    IsoCount,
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

use Slot::*;

/// Road kinds of the `road` parameter.
pub const ROAD_FLAT: i32 = 0;
pub const ROAD_BUMP: i32 = 1;
pub const ROAD_SINE: i32 = 2;
pub const ROAD_ISO8608: i32 = 3;

pub static VARIABLES: [Variable<Slot>; 25] = {
    let w = Wheel::TYPICAL;
    [
        Variable::parameter("m_u", MU, "kg", w.m_u, Positive, "Unsprung mass"),
        Variable::parameter("k_t", KT, "N/m", w.k_t, Positive, "Tyre vertical stiffness"),
        Variable::parameter(
            "c_t",
            CT,
            "N.s/m",
            w.c_t,
            NonNegative,
            "Tyre damping (0 for the Zuo-Zhang closed form)",
        ),
        Variable::parameter(
            "speed",
            Speed,
            "m/s",
            96.0 / 3.6,
            Positive,
            "Vehicle speed (96 km/h by default)",
        ),
        Variable::integer_parameter(
            "road",
            RoadKind,
            ROAD_BUMP,
            0,
            3,
            "Road: 0 flat, 1 bump, 2 sine, 3 ISO 8608 random",
        ),
        Variable::integer_parameter(
            "road_class",
            RoadClass,
            2,
            0,
            7,
            "ISO 8608 class, 0 = A ... 7 = H (Gd(n0) = 16e-6 * 4^class m^3)",
        ),
        Variable::integer_parameter(
            "seed",
            Seed,
            1,
            0,
            i32::MAX,
            "Seed of the ISO 8608 road's random phases and frequencies",
        ),
        Variable::parameter(
            "bump_height",
            BumpHeight,
            "m",
            0.05,
            Finite,
            "Height of the 1 - cos bump",
        ),
        Variable::parameter("bump_length", BumpLength, "m", 2.0, Positive, "Length of the bump"),
        Variable::parameter(
            "bump_position",
            BumpPosition,
            "m",
            5.0,
            NonNegative,
            "Distance from the start to the bump",
        ),
        Variable::parameter(
            "sine_amplitude",
            SineAmplitude,
            "m",
            0.01,
            Finite,
            "Amplitude of the sine road",
        ),
        Variable::parameter(
            "sine_wavelength",
            SineWavelength,
            "m",
            10.0,
            Positive,
            "Wavelength of the sine road",
        ),
        Variable::parameter(
            "iso_n_min",
            IsoNMin,
            "1/m",
            0.011,
            Positive,
            "Lowest spatial frequency of the ISO 8608 road, cycles/m",
        ),
        Variable::parameter(
            "iso_n_max",
            IsoNMax,
            "1/m",
            2.83,
            Positive,
            "Highest spatial frequency of the ISO 8608 road, cycles/m",
        ),
        Variable::integer_parameter(
            "iso_count",
            IsoCount,
            500,
            1,
            100_000,
            "Number of cosines of the ISO 8608 road",
        ),
        Variable::parameter("y0", Y0, "m", 0.0, Finite, "Initial hub displacement"),
        Variable::parameter("v0", V0, "m/s", 0.0, Finite, "Initial hub velocity"),
        Variable::input(
            "F_strut",
            FStrut,
            Continuous,
            "N",
            0.0,
            Finite,
            "Force of the suspension strut on the hub, positive up (connect BallScrewEHSA.F_base)",
        ),
        Variable::output(
            "y_hub",
            YHub,
            Continuous,
            "m",
            &[],
            "Hub displacement (connect to BallScrewEHSA.y_base)",
        ),
        Variable::output(
            "v_hub",
            VHub,
            Continuous,
            "m/s",
            &[],
            "Hub velocity (connect to BallScrewEHSA.v_base)",
        ),
        Variable::output(
            "a_hub",
            AHub,
            Continuous,
            "m/s2",
            &[FStrut],
            "Hub acceleration (connect to BallScrewEHSA.a_base)",
        ),
        Variable::output("r_road", RRoad, Continuous, "m", &[], "Road height under the tyre"),
        Variable::output("v_road", VRoad, Continuous, "m/s", &[], "Rate of the road height"),
        Variable::output(
            "F_tyre",
            FTyre,
            Continuous,
            "N",
            &[],
            "Force of the road on the tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)",
        ),
        Variable::output("x_road", XRoad, Continuous, "m", &[], "Distance travelled"),
    ]
};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Settings {
    wheel: Wheel,
    speed: f64,
    road: i32,
    road_class: i32,
    seed: i32,
    bump: [f64; 3],
    sine: [f64; 2],
    iso_band: [f64; 2],
    iso_count: i32,
    y0: f64,
    v0: f64,
}

impl Settings {
    fn road(&self) -> Road {
        match self.road {
            ROAD_BUMP => Road::bump(self.bump[0], self.bump[1], self.bump[2], self.speed),
            ROAD_SINE => Road::sine(self.sine[0], self.sine[1], self.speed),
            ROAD_ISO8608 => Road::iso8608(
                self.road_class as u32,
                self.speed,
                self.seed as u64,
                self.iso_band[0],
                self.iso_band[1],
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

    fn hub_acceleration(&self) -> f64 {
        let w = self.settings.wheel;
        let (r, rd) = self.system().road().at(self.time);
        (self.f_strut - w.k_t * (self.y - r) - w.c_t * (self.v - rd)) / w.m_u
    }

    fn value(&self, slot: Slot) -> f64 {
        let s = &self.settings;
        let road = || self.system().road().at(self.time);
        match slot {
            MU => s.wheel.m_u,
            KT => s.wheel.k_t,
            CT => s.wheel.c_t,
            Speed => s.speed,
            BumpHeight => s.bump[0],
            BumpLength => s.bump[1],
            BumpPosition => s.bump[2],
            SineAmplitude => s.sine[0],
            SineWavelength => s.sine[1],
            IsoNMin => s.iso_band[0],
            IsoNMax => s.iso_band[1],
            Y0 => s.y0,
            V0 => s.v0,
            FStrut => self.f_strut,
            YHub => self.y,
            VHub => self.v,
            AHub => self.hub_acceleration(),
            RRoad => road().0,
            VRoad => road().1,
            FTyre => {
                let (r, rd) = road();
                s.wheel.k_t * (r - self.y) + s.wheel.c_t * (rd - self.v)
            }
            XRoad => s.speed * (self.time - self.start_time),
            RoadKind | RoadClass | Seed | IsoCount => f64::from(self.get_integer(slot)),
        }
    }
}

impl Model for QuarterCarRoad {
    type Slot = Slot;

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
        max_output_derivative_order: 1,
        max_input_derivative_order: 1,
    };

    fn guid() -> &'static str {
        static GUID: OnceLock<String> = OnceLock::new();
        GUID.get_or_init(xml::guid::<Self>)
    }

    fn variables() -> &'static [Variable<Slot>] {
        &VARIABLES
    }

    fn new() -> Self {
        let start = |slot: Slot| {
            VARIABLES
                .iter()
                .find(|v| v.slot == slot)
                .and_then(|v| v.start)
                .unwrap_or(0.0)
        };
        let settings = Settings {
            wheel: Wheel::TYPICAL,
            speed: start(Speed),
            road: start(RoadKind) as i32,
            road_class: start(RoadClass) as i32,
            seed: start(Seed) as i32,
            bump: [start(BumpHeight), start(BumpLength), start(BumpPosition)],
            sine: [start(SineAmplitude), start(SineWavelength)],
            iso_band: [start(IsoNMin), start(IsoNMax)],
            iso_count: start(IsoCount) as i32,
            y0: 0.0,
            v0: 0.0,
        };
        Self {
            settings,
            f_strut: 0.0,
            f_rate: 0.0,
            y: 0.0,
            v: 0.0,
            time: 0.0,
            start_time: 0.0,
            system: OnceCell::new(),
        }
    }

    fn get_real(&self, slot: Slot) -> f64 {
        self.value(slot)
    }

    fn set_real(&mut self, slot: Slot, value: f64) {
        let s = &mut self.settings;
        match slot {
            MU => s.wheel.m_u = value,
            KT => s.wheel.k_t = value,
            CT => s.wheel.c_t = value,
            Speed => s.speed = value,
            BumpHeight => s.bump[0] = value,
            BumpLength => s.bump[1] = value,
            BumpPosition => s.bump[2] = value,
            SineAmplitude => s.sine[0] = value,
            SineWavelength => s.sine[1] = value,
            IsoNMin => s.iso_band[0] = value,
            IsoNMax => s.iso_band[1] = value,
            Y0 => s.y0 = value,
            V0 => s.v0 = value,
            FStrut => {
                self.f_strut = value;
                return;
            }
            _ => return,
        }
        // Parameters are fixed: the run restarts from them.
        self.system = OnceCell::new();
        self.start(self.start_time);
    }

    fn get_integer(&self, slot: Slot) -> i32 {
        let s = &self.settings;
        match slot {
            RoadKind => s.road,
            RoadClass => s.road_class,
            Seed => s.seed,
            IsoCount => s.iso_count,
            _ => 0,
        }
    }

    fn set_integer(&mut self, slot: Slot, value: i32) {
        let s = &mut self.settings;
        match slot {
            RoadKind => s.road = value,
            RoadClass => s.road_class = value,
            Seed => s.seed = value,
            IsoCount => s.iso_count = value,
            _ => return,
        }
        self.system = OnceCell::new();
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let [n_min, n_max] = self.settings.iso_band;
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

    fn do_step(&mut self, time: f64, step: f64) -> Result<(), String> {
        self.system();
        let force = LinearForce {
            f0: self.f_strut,
            f1: self.f_rate,
            t0: time,
        };
        let mut x = DVector::from_vec(vec![self.y, self.v]);
        self.system
            .get_mut()
            .expect("built above")
            .step(&mut x, time, step, force);
        self.y = x[0];
        self.v = x[1];
        self.f_strut += self.f_rate * step;
        self.f_rate = 0.0;
        self.time = time + step;
        Ok(())
    }

    fn set_input_derivative(&mut self, slot: Slot, _order: usize, value: f64) -> Result<(), String> {
        match slot {
            FStrut => {
                self.f_rate = value;
                Ok(())
            }
            other => Err(format!("{other:?} is not an input")),
        }
    }

    fn output_derivative(&self, slot: Slot, _order: usize) -> f64 {
        let w = self.settings.wheel;
        let road = self.system().road();
        let (_, rd) = road.at(self.time);
        let rdd = road.acceleration(self.time);
        let a = self.hub_acceleration();
        match slot {
            YHub => self.v,
            VHub => a,
            AHub => (self.f_rate - w.k_t * (self.v - rd) - w.c_t * (a - rdd)) / w.m_u,
            RRoad => rd,
            VRoad => rdd,
            FTyre => w.k_t * (rd - self.v) + w.c_t * (rdd - a),
            XRoad => self.settings.speed,
            _ => 0.0,
        }
    }

    fn directional_derivative(&self, unknowns: &[Slot], knowns: &[Slot], seed: &[f64], out: &mut [f64]) {
        // Every output is affine in the input F_strut and the initial state,
        // and a_hub = (F - k_t (y - r) - c_t (v - r')) / m_u: exact partials
        // for those; other parameters act through the road and are taken by
        // central differences of a rebuilt model (relative step 1e-6).
        for (unknown, value) in unknowns.iter().zip(out.iter_mut()) {
            *value = knowns
                .iter()
                .zip(seed)
                .map(|(known, s)| s * self.partial(*unknown, *known))
                .sum();
        }
    }

    fn check_state(&self) -> Result<(), String> {
        let finite = [self.f_strut, self.f_rate, self.y, self.v, self.time, self.start_time]
            .iter()
            .all(|x| x.is_finite());
        if !finite || self.time < self.start_time {
            return Err("the state holds a non-finite number or a time before its start".into());
        }
        if self.settings.road == ROAD_ISO8608 && self.settings.iso_band[0] >= self.settings.iso_band[1] {
            return Err("the state's ISO 8608 band is empty".into());
        }
        Ok(())
    }
}

impl QuarterCarRoad {
    fn partial(&self, unknown: Slot, known: Slot) -> f64 {
        let w = self.settings.wheel;
        match (unknown, known) {
            (AHub, FStrut) => 1.0 / w.m_u,
            (_, FStrut) => 0.0,
            (YHub, Y0) | (VHub, V0) => 1.0,
            (AHub, Y0) | (FTyre, Y0) => -w.k_t / if unknown == AHub { w.m_u } else { 1.0 },
            (AHub, V0) | (FTyre, V0) => -w.c_t / if unknown == AHub { w.m_u } else { 1.0 },
            (YHub | VHub, _) => 0.0,
            _ => {
                let x = self.get_real(known);
                let h = 1e-6 * x.abs().max(1e-3);
                let shifted = |dx: f64| {
                    let mut m = self.clone();
                    m.set_real(known, x + dx);
                    m.time = self.time;
                    m.y = self.y;
                    m.v = self.v;
                    m.get_real(unknown)
                };
                (shifted(h) - shifted(-h)) / (2.0 * h)
            }
        }
    }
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
matrix exponential; bump edges are breakpoints.</p>
"#;
