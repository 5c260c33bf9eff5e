//! Ball-screw energy-harvesting shock absorber (BS-EHSA) as an FMI 2.0
//! Co-Simulation FMU: the variable table and the glue from the framework to
//! the physics. The physics is in [`ehsa_physics`], the FMI machinery in
//! [`fmu_framework`]; this crate is the FMU's `cdylib`.

#![forbid(unsafe_code)]

pub use ehsa_physics as physics;
pub use fmu_framework as fmi;

use fmu_framework::variables::Validity::{Finite, Fraction, NonNegative, Positive};
use fmu_framework::variables::Variability::{Continuous, Discrete};
use fmu_framework::{
    Configuration, DefaultExperiment, DirectionalDerivative, Field, InputDerivatives, Model, ModelExchange, ModelInfo,
    OutputDerivatives, Row, Step, Variable,
};
use physics::extended::{EXIT_SLOTS, ExtendedHarvester, Extensions, Rates};
use physics::{
    Dual, Harvester, Input, Inputs, MAX_INPUT_DERIVATIVE_ORDER, Param, Params, Point, Quantity, Scalar, evaluate,
};
use serde::{Deserialize, Serialize};

fmu_framework::export_fmi2!(BallScrewEhsa);
fmu_framework::export_fmi3!(BallScrewEhsa);

/// The model this library's exported `fmi2*` symbols serve.
pub type ExportedModel = BallScrewEhsa;

/// What a variable is to the physics: a parameter, an input or a computed
/// quantity (the tag of its table row).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Slot {
    Param(Param),
    Input(Input),
    Quantity(Quantity),
    /// A parameter of the opt-in extensions (docs/model-notes.md, Sect. 9).
    Extension,
    /// An energy of the balance (docs/model-notes.md, Sect. 9).
    Energy(Energy),
    /// The regime the strut is in.
    Mode,
    /// The power of a loss of the extensions, its energy's derivative.
    Power(Energy),
    /// The coil current as a state (Model Exchange), and its rate.
    CoilCurrent,
    CoilRate,
    /// The guard of the regime's exit in this slot: an event indicator.
    Guard(usize),
}

/// The energies of the balance `E_in = E_load + E_int + E_friction + E_stop +
/// E_diode + E_bat + E_stored - E_stored(0)`, beside `E_load` and `E_int`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Energy {
    In,
    Friction,
    Stop,
    Diode,
    Bat,
    Stored,
}

use Slot::{Extension as X, Input as In, Param as P, Quantity as Q};

const R_LOAD: Slot = In(Input::RLoad);
const Y_BASE: Slot = In(Input::YBase);
const V_BASE: Slot = In(Input::VBase);
const A_BASE: Slot = In(Input::ABase);

/// A parameter field of the harvester. Parameters are fixed: set before the
/// run, so the initial state follows z0 and v0.
macro_rules! param {
    ($field:ident) => {
        Field {
            get: |e| e.harvester.params().$field,
            set: |e, x| {
                let mut params = *e.harvester.params();
                params.$field = x;
                e.harvester.set_params(params);
            },
        }
    };
}

/// A parameter of the extensions, checked as a whole when initialization ends.
macro_rules! extension {
    ($field:ident) => {
        fmu_framework::field!(ext.$field)
    };
}

/// An Integer parameter of the extensions.
macro_rules! integer_extension {
    ($field:ident) => {
        fmu_framework::integer_field!(ext.$field)
    };
}

/// An input field of the harvester, passed on to the extended state (whose
/// Model Exchange outputs follow the inputs as they are set).
macro_rules! input {
    ($field:ident) => {
        Field {
            get: |e| e.harvester.inputs.$field,
            set: |e, x| {
                e.harvester.inputs.$field = x;
                e.pass_inputs();
            },
        }
    };
}

/// An exit guard's row: the event indicator in `slot`.
macro_rules! guard {
    ($slot:literal, $name:literal) => {
        Variable::output(
            $name,
            Continuous,
            "1",
            |e: &BallScrewEhsa| e.guards()[$slot],
            Slot::Guard($slot),
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Event indicator: the guard of the current regime's exit in this slot, in the guarded quantity's unit (N, m, m/s, V or A); the regime is left where it turns positive. -1 where the regime has fewer exits, and without extensions",
        )
    };
}

/// The variable table: names, value references (the row index), units,
/// start values, checks and dependencies. Start values are Table 1 of the
/// paper with the hard spring and its headline case.
pub static VARIABLES: [Row<BallScrewEhsa>; 76] = {
    let p = Params::PAPER;
    let u = Inputs::PAPER;
    let x = Extensions::OFF;
    [
        Variable::parameter("m", "kg", p.m, Positive, param!(m), P(Param::M), "Sprung mass"),
        Variable::parameter(
            "k",
            "N/m",
            p.k,
            NonNegative,
            param!(k),
            P(Param::K),
            "Total spring constant (Table 1: soft 10795, hard 73320)",
        ),
        Variable::parameter(
            "k_t",
            "N.m/A",
            p.k_t,
            NonNegative,
            param!(k_t),
            P(Param::KT),
            "Torque constant of the DC motor",
        ),
        Variable::parameter(
            "k_e",
            "V.s/rad",
            p.k_e,
            NonNegative,
            param!(k_e),
            P(Param::KE),
            "Back-EMF coefficient of the DC motor",
        ),
        Variable::parameter(
            "R_int",
            "Ohm",
            p.r_int,
            Positive,
            param!(r_int),
            P(Param::RInt),
            "Internal resistance of the DC motor",
        ),
        Variable::parameter(
            "J_m",
            "kg.m2",
            p.j_m,
            NonNegative,
            param!(j_m),
            P(Param::JM),
            "Rotor inertia of the DC motor",
        ),
        Variable::parameter(
            "J_g",
            "kg.m2",
            p.j_g,
            NonNegative,
            param!(j_g),
            P(Param::JG),
            "Rotor inertia of the gearhead",
        ),
        Variable::parameter(
            "J_b",
            "kg.m2",
            p.j_b,
            NonNegative,
            param!(j_b),
            P(Param::JB),
            "Rotor inertia of the ball screw",
        ),
        Variable::parameter(
            "k_g",
            "1",
            p.k_g,
            Positive,
            param!(k_g),
            P(Param::KG),
            "Gear ratio of the gearhead",
        ),
        Variable::parameter(
            "eta_g",
            "1",
            p.eta_g,
            Fraction,
            param!(eta_g),
            P(Param::EtaG),
            "Efficiency of the gearhead, in (0, 1]",
        ),
        Variable::parameter(
            "lead",
            "m",
            p.lead,
            Positive,
            param!(lead),
            P(Param::Lead),
            "Lead of the ball screw per revolution (d = lead / 2 pi)",
        ),
        Variable::parameter(
            "eta_b",
            "1",
            p.eta_b,
            Fraction,
            param!(eta_b),
            P(Param::EtaB),
            "Efficiency of the ball screw, in (0, 1]",
        ),
        Variable::parameter(
            "A",
            "m",
            p.amplitude,
            Finite,
            param!(amplitude),
            P(Param::Amplitude),
            "Amplitude of the internal sinusoidal base motion A sin(2 pi f t); 0 to drive the base from the inputs only",
        ),
        Variable::parameter(
            "f",
            "Hz",
            p.frequency,
            NonNegative,
            param!(frequency),
            P(Param::Frequency),
            "Frequency of the internal sinusoidal base motion",
        ),
        Variable::parameter(
            "z0",
            "m",
            p.z0,
            Finite,
            param!(z0),
            P(Param::Z0),
            "Initial stroke (body minus base, from static equilibrium)",
        ),
        Variable::parameter(
            "v0",
            "m/s",
            p.v0,
            Finite,
            param!(v0),
            P(Param::V0),
            "Initial stroke velocity",
        ),
        Variable::input(
            "R_load",
            Discrete,
            "Ohm",
            u.r_load,
            NonNegative,
            input!(r_load),
            R_LOAD,
            "External load resistance; may change between steps, held over a step",
        ),
        Variable::input(
            "y_base",
            Continuous,
            "m",
            u.y_base,
            Finite,
            input!(y_base),
            Y_BASE,
            "External base (wheel hub) displacement, added to the internal sine",
        ),
        Variable::input(
            "v_base",
            Continuous,
            "m/s",
            u.v_base,
            Finite,
            input!(v_base),
            V_BASE,
            "External base velocity, added to the internal sine's",
        ),
        Variable::input(
            "a_base",
            Continuous,
            "m/s2",
            u.a_base,
            Finite,
            input!(a_base),
            A_BASE,
            "External base acceleration, added to the internal sine's; drives the dynamics",
        ),
        Variable::output(
            "z",
            Continuous,
            "m",
            |e: &BallScrewEhsa| e.quantity(Quantity::Z),
            Q(Quantity::Z),
            &[],
            "Stroke: body displacement relative to the base",
        )
        .state(|e, x| e.set_state(Q(Quantity::Z), x), 0.01),
        Variable::output(
            "v",
            Continuous,
            "m/s",
            |e: &BallScrewEhsa| e.quantity(Quantity::V),
            Q(Quantity::V),
            &["v"],
            "Stroke velocity",
        )
        .state(|e, x| e.set_state(Q(Quantity::V), x), 0.1)
        .derivative_of("z"),
        Variable::output(
            "a",
            Continuous,
            "m/s2",
            |e: &BallScrewEhsa| e.quantity(Quantity::A),
            Q(Quantity::A),
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Stroke acceleration",
        )
        .derivative_of("v"),
        Variable::output(
            "x_body",
            Continuous,
            "m",
            |e| e.quantity(Quantity::XBody),
            Q(Quantity::XBody),
            &["z", "y_base"],
            "Absolute body displacement, base plus stroke",
        ),
        Variable::output(
            "v_body",
            Continuous,
            "m/s",
            |e| e.quantity(Quantity::VBody),
            Q(Quantity::VBody),
            &["v", "v_base"],
            "Absolute body velocity",
        ),
        Variable::output(
            "a_body",
            Continuous,
            "m/s2",
            |e| e.quantity(Quantity::ABody),
            Q(Quantity::ABody),
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Absolute body acceleration",
        ),
        Variable::output(
            "theta_dot",
            Continuous,
            "rad/s",
            |e| e.quantity(Quantity::ThetaDot),
            Q(Quantity::ThetaDot),
            &["v"],
            "Generator shaft speed, v / (d eta_b) (Eq. 4)",
        ),
        Variable::output(
            "V_emf",
            Continuous,
            "V",
            |e| e.quantity(Quantity::VEmf),
            Q(Quantity::VEmf),
            &["v"],
            "Back-EMF, k_e k_g eta_g theta_dot (Eq. 2)",
        ),
        Variable::output(
            "I",
            Continuous,
            "A",
            |e| e.quantity(Quantity::Current),
            Q(Quantity::Current),
            &["v", "I_coil", "R_load"],
            "Current, V_emf / (R_int + R_load) (Eq. 1)",
        ),
        Variable::output(
            "V_load",
            Continuous,
            "V",
            |e| e.quantity(Quantity::VLoad),
            Q(Quantity::VLoad),
            &["v", "I_coil", "R_load"],
            "Voltage across the load, I R_load",
        ),
        Variable::output(
            "F_b",
            Continuous,
            "N",
            |e| e.quantity(Quantity::FB),
            Q(Quantity::FB),
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Ball-screw force, c_eq v + (m_eq - m) a (Eq. 5)",
        ),
        Variable::output(
            "F_base",
            Continuous,
            "N",
            |e| e.quantity(Quantity::FBase),
            Q(Quantity::FBase),
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Force of the strut (spring and ball screw) on the base, k z + F_b, positive in tension (pulls the base towards the body); equals -m a_body",
        ),
        Variable::output(
            "P_load",
            Continuous,
            "W",
            |e: &BallScrewEhsa| e.quantity(Quantity::PLoad),
            Q(Quantity::PLoad),
            &["v", "I_coil", "R_load"],
            "Power into the load, I^2 R_load (Eq. 9 corrected)",
        )
        .derivative_of("E_load"),
        Variable::output(
            "P_int",
            Continuous,
            "W",
            |e: &BallScrewEhsa| e.quantity(Quantity::PInt),
            Q(Quantity::PInt),
            &["v", "I_coil", "R_load"],
            "Power lost in the internal resistance, I^2 R_int",
        )
        .derivative_of("E_int"),
        Variable::output(
            "E_load",
            Continuous,
            "J",
            |e: &BallScrewEhsa| e.quantity(Quantity::ELoad),
            Q(Quantity::ELoad),
            &[],
            "Energy delivered to the load since the start, integrated exactly",
        )
        .state(|e, x| e.set_state(Q(Quantity::ELoad), x), 1.0),
        Variable::output(
            "E_int",
            Continuous,
            "J",
            |e: &BallScrewEhsa| e.quantity(Quantity::EInt),
            Q(Quantity::EInt),
            &[],
            "Energy lost in the internal resistance since the start",
        )
        .state(|e, x| e.set_state(Q(Quantity::EInt), x), 1.0),
        Variable::output(
            "P_avg",
            Continuous,
            "W",
            |e| e.quantity(Quantity::PAvg),
            Q(Quantity::PAvg),
            &["E_load"],
            "Mean load power since the start, E_load / elapsed time (0 at the start)",
        ),
        Variable::output(
            "c_eq",
            Discrete,
            "N.s/m",
            |e| e.quantity(Quantity::CEq),
            Q(Quantity::CEq),
            &["R_load"],
            "Equivalent damping (Eq. 8)",
        ),
        Variable::calculated(
            "m_eq",
            "kg",
            |e| e.quantity(Quantity::MEq),
            Q(Quantity::MEq),
            "Equivalent mass, m plus the inertance of the rotating parts (Eq. 7)",
        ),
        Variable::calculated(
            "omega_n",
            "rad/s",
            |e| e.quantity(Quantity::OmegaN),
            Q(Quantity::OmegaN),
            "Undamped natural pulsation sqrt(k / m_eq)",
        ),
        Variable::calculated(
            "f_n",
            "Hz",
            |e| e.quantity(Quantity::FN),
            Q(Quantity::FN),
            "Undamped natural frequency omega_n / (2 pi)",
        ),
        Variable::integer_parameter(
            "load_type",
            x.load_type,
            0,
            2,
            integer_extension!(load_type),
            X,
            "Electrical load: 0 the resistor R_load (the paper's), 1 a diode bridge into R_load, 2 a diode bridge into a battery (V_bat, R_bat)",
        ),
        Variable::integer_parameter(
            "efficiency_model",
            x.efficiency_model,
            0,
            1,
            integer_extension!(efficiency_model),
            X,
            "0: the paper's efficiencies in the kinematics; 1: power flow: lossless kinematics, eta_g and eta_b applied to the power flowing toward the generator, eta_g_back and eta_b_back to the power flowing back",
        ),
        Variable::parameter(
            "eta_b_back",
            "1",
            x.eta_b_back,
            Fraction,
            extension!(eta_b_back),
            X,
            "Back-driving efficiency of the ball screw (efficiency_model 1), in (0, 1]",
        ),
        Variable::parameter(
            "eta_g_back",
            "1",
            x.eta_g_back,
            Fraction,
            extension!(eta_g_back),
            X,
            "Back-driving efficiency of the gearhead (efficiency_model 1), in (0, 1]",
        ),
        Variable::parameter(
            "F_c",
            "N",
            x.f_c,
            NonNegative,
            extension!(f_c),
            X,
            "Coulomb friction at the rod while it slides, F_c sign(v); 0 = none",
        ),
        Variable::parameter(
            "F_s",
            "N",
            x.f_s,
            NonNegative,
            extension!(f_s),
            X,
            "Static friction at the rod: at rest it sticks while the force that would move it is at most F_s; must be >= F_c; 0 = no sticking",
        ),
        Variable::parameter(
            "c_v",
            "N.s/m",
            x.c_v,
            NonNegative,
            extension!(c_v),
            X,
            "Viscous friction at the rod, c_v v",
        ),
        Variable::parameter(
            "stroke_max",
            "m",
            x.stroke_max,
            NonNegative,
            extension!(stroke_max),
            X,
            "Free stroke either way from equilibrium before the end stops engage; 0 = no end stops (else k_stop > 0)",
        ),
        Variable::parameter(
            "k_stop",
            "N/m",
            x.k_stop,
            NonNegative,
            extension!(k_stop),
            X,
            "End-stop stiffness beyond stroke_max",
        ),
        Variable::parameter(
            "c_stop",
            "N.s/m",
            x.c_stop,
            NonNegative,
            extension!(c_stop),
            X,
            "End-stop damping; the stop force is clipped so that it never pulls the rod",
        ),
        Variable::parameter(
            "L_coil",
            "H",
            x.l_coil,
            NonNegative,
            extension!(l_coil),
            X,
            "Coil inductance (the current becomes a state); 0 = none",
        ),
        Variable::parameter(
            "V_d",
            "V",
            x.v_d,
            NonNegative,
            extension!(v_d),
            X,
            "Forward voltage per diode of the bridge (load_type 1 and 2); two conduct at a time",
        ),
        Variable::parameter(
            "V_bat",
            "V",
            x.v_bat,
            NonNegative,
            extension!(v_bat),
            X,
            "Battery EMF (load_type 2): the bridge conducts while |V_emf| > V_bat + 2 V_d",
        ),
        Variable::parameter(
            "R_bat",
            "Ohm",
            x.r_bat,
            NonNegative,
            extension!(r_bat),
            X,
            "Battery series resistance (load_type 2)",
        ),
        Variable::output(
            "E_in",
            Continuous,
            "J",
            |e| e.energy(Energy::In),
            Slot::Energy(Energy::In),
            &["z", "v", "v_base", "E_load", "E_int", "I_coil", "E_friction", "E_stop", "E_diode", "E_bat"],
            "Work done by the base on the strut since initialization ended, the integral of -F_base y' (0 before)",
        ),
        Variable::output(
            "E_friction",
            Continuous,
            "J",
            |e: &BallScrewEhsa| e.energy(Energy::Friction),
            Slot::Energy(Energy::Friction),
            &[],
            "Energy lost in friction at the rod (Coulomb F_c |v| and viscous c_v v^2) and, with efficiency_model 1, in the transmission (F_t v less the power reaching the generator and the rotating inertia) since the start",
        )
        .state(|e, x| e.set_state(Slot::Energy(Energy::Friction), x), 1.0),
        Variable::output(
            "E_stop",
            Continuous,
            "J",
            |e: &BallScrewEhsa| e.energy(Energy::Stop),
            Slot::Energy(Energy::Stop),
            &[],
            "Energy lost in the end stops since the start (their damping, and the spring energy a clipped stop does not return)",
        )
        .state(|e, x| e.set_state(Slot::Energy(Energy::Stop), x), 1.0),
        Variable::output(
            "E_diode",
            Continuous,
            "J",
            |e: &BallScrewEhsa| e.energy(Energy::Diode),
            Slot::Energy(Energy::Diode),
            &[],
            "Energy lost in the diode bridge since the start, the integral of 2 V_d |I|",
        )
        .state(|e, x| e.set_state(Slot::Energy(Energy::Diode), x), 1.0),
        Variable::output(
            "E_bat",
            Continuous,
            "J",
            |e: &BallScrewEhsa| e.energy(Energy::Bat),
            Slot::Energy(Energy::Bat),
            &[],
            "Energy into the battery (load_type 2) since the start, the integral of V_bat |I| + R_bat I^2",
        )
        .state(|e, x| e.set_state(Slot::Energy(Energy::Bat), x), 1.0),
        Variable::output(
            "E_stored",
            Continuous,
            "J",
            |e| e.energy(Energy::Stored),
            Slot::Energy(Energy::Stored),
            &["z", "v", "v_base", "I_coil"],
            "Energy stored now: kinetic of the sprung mass m v_body^2 / 2 and of the rotating parts (m_eq - m) v^2 / 2, or with efficiency_model 1 J_m w_m^2 / 2 + (J_g + J_b) w_s^2 / 2, spring k z^2 / 2, end-stop and magnetic L_coil I^2 / 2",
        ),
        Variable::integer_output(
            "mode",
            |e| e.mode(),
            Slot::Mode,
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Regime of the strut: 0 without extensions; else 100 (bridge: 1 conducting negative, 2 blocking, 3 conducting positive) + 10 (stop: 1 on the lower, 2 free, 3 on the upper, 0 and 4 on the lower and upper with the stop force clipped) + (rod: 1 sliding down, 2 stuck, 3 sliding up), with efficiency_model 1 plus 1000 (gearhead) and 10000 (screw) times the power's direction (1 toward the generator, 2 back-driven, 0 none: stuck)",
        ),
        Variable::output(
            "I_coil",
            Continuous,
            "A",
            |e: &BallScrewEhsa| e.coil_current(),
            Slot::CoilCurrent,
            &[],
            "Coil current as a continuous state (with L_coil > 0 it is I; 0 without an inductance)",
        )
        .state(|e, x| e.set_state(Slot::CoilCurrent, x), 1.0),
        Variable::output(
            "dI_coil",
            Continuous,
            "A/s",
            |e: &BallScrewEhsa| e.rate(Slot::CoilRate),
            Slot::CoilRate,
            &["v", "I_coil", "R_load"],
            "Rate of the coil current, (V_emf - bridge threshold - R I) / L_coil while conducting (0 without an inductance)",
        )
        .derivative_of("I_coil"),
        Variable::output(
            "P_friction",
            Continuous,
            "W",
            |e: &BallScrewEhsa| e.rate(Slot::Power(Energy::Friction)),
            Slot::Power(Energy::Friction),
            &["z", "v", "I_coil", "R_load", "a_base"],
            "Power lost in friction and, with efficiency_model 1, in the transmission (0 without extensions)",
        )
        .derivative_of("E_friction"),
        Variable::output(
            "P_stop",
            Continuous,
            "W",
            |e: &BallScrewEhsa| e.rate(Slot::Power(Energy::Stop)),
            Slot::Power(Energy::Stop),
            &["z", "v"],
            "Power lost in the end stops (0 off them)",
        )
        .derivative_of("E_stop"),
        Variable::output(
            "P_diode",
            Continuous,
            "W",
            |e: &BallScrewEhsa| e.rate(Slot::Power(Energy::Diode)),
            Slot::Power(Energy::Diode),
            &["v", "I_coil", "R_load"],
            "Power lost in the diode bridge, 2 V_d |I|",
        )
        .derivative_of("E_diode"),
        Variable::output(
            "P_bat",
            Continuous,
            "W",
            |e: &BallScrewEhsa| e.rate(Slot::Power(Energy::Bat)),
            Slot::Power(Energy::Bat),
            &["v", "I_coil"],
            "Power into the battery, V_bat |I| + R_bat I^2",
        )
        .derivative_of("E_bat"),
        guard!(0, "exit_guard_1"),
        guard!(1, "exit_guard_2"),
        guard!(2, "exit_guard_3"),
        guard!(3, "exit_guard_4"),
        guard!(4, "exit_guard_5"),
        guard!(5, "exit_guard_6"),
        guard!(6, "exit_guard_7"),
        guard!(7, "exit_guard_8"),
    ]
};

/// The BS-EHSA FMU model.
#[derive(Debug, Serialize, Deserialize)]
pub struct BallScrewEhsa {
    harvester: Harvester,
    /// The opt-in extensions; all off is the paper's model.
    ext: Extensions,
    /// `E_stored` when initialization ended (`E_in` is 0 until then).
    stored_at_start: Option<f64>,
    /// With any extension on, from the end of initialization: the state,
    /// integrated by the extended stepper (the harvester then keeps the
    /// inputs and the time, and mirrors z, v, E_load and E_int).
    extended: Option<Box<ExtendedHarvester>>,
    /// The extended regime is classified afresh at the first step (or
    /// Model Exchange's first event), once the importer has set the inputs.
    fresh: bool,
    /// A Model Exchange instance: its importer integrates the states.
    model_exchange: bool,
    /// Model Exchange's states that the extended state holds with the
    /// extensions on, held here while they are off (the importer's solver
    /// keeps them at 0).
    held: Held,
}

/// What a derivative by differences moves, to be put back bit for bit.
struct Saved {
    harvester: Harvester,
    ext: Extensions,
    held: Held,
    extended: Option<ExtendedMoved>,
}

/// The extended state's fields a difference moves.
type ExtendedMoved = (f64, f64, f64, f64, f64, [f64; 3], f64, physics::extended::Energies);

impl Saved {
    fn of(m: &BallScrewEhsa) -> Self {
        Self {
            harvester: m.harvester.clone(),
            ext: m.ext,
            held: m.held,
            extended: m
                .extended
                .as_deref()
                .map(|x| (x.time, x.z, x.v, x.current, x.v_base, x.a_base, x.r_load, x.energies)),
        }
    }

    fn restore(&self, m: &mut BallScrewEhsa) {
        m.harvester.clone_from(&self.harvester);
        (m.ext, m.held) = (self.ext, self.held);
        if let (Some(x), Some(saved)) = (m.extended.as_deref_mut(), self.extended) {
            (x.time, x.z, x.v, x.current, x.v_base, x.a_base, x.r_load, x.energies) = saved;
        }
    }
}

/// The coil current and the extensions' losses as Model Exchange states,
/// with the extensions off.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Held {
    current: f64,
    friction: f64,
    stop: f64,
    diode: f64,
    bat: f64,
}

impl Clone for BallScrewEhsa {
    fn clone(&self) -> Self {
        let mut to = Self::new();
        to.clone_from(self);
        to
    }

    /// Field by field, the boxed extended state in its own box: an FMU state
    /// taken or restored in place allocates nothing, extensions on or off.
    fn clone_from(&mut self, source: &Self) {
        let Self {
            harvester,
            ext,
            stored_at_start,
            extended,
            fresh,
            model_exchange,
            held,
        } = source;
        self.harvester.clone_from(harvester);
        (self.ext, self.stored_at_start, self.fresh) = (*ext, *stored_at_start, *fresh);
        (self.model_exchange, self.held) = (*model_exchange, *held);
        self.extended.clone_from(extended);
    }
}

/// `E_stored` of the paper's model: kinetic energy of the sprung mass and of
/// the rotating parts (the inertance `m_eq - m` at the stroke velocity),
/// spring energy.
fn stored_energy<T: Scalar>(p: &Params<T>, q: &[T; Quantity::COUNT]) -> T {
    let (z, v, v_body) = (
        q[Quantity::Z as usize],
        q[Quantity::V as usize],
        q[Quantity::VBody as usize],
    );
    T::constant(0.5) * (p.m * v_body * v_body + p.k * z * z + p.added_mass() * v * v)
}

/// `E_in` of the paper's model, exact to rounding with no integral of its
/// own: `m x_body'' y' = d/dt (E_stored) + c_eq z'^2` follows from Eq. 6, and
/// `c_eq z'^2 = (k_t / k_e) (P_load + P_int)` whatever `R_load` does, so
/// `E_in = (k_t / k_e) (E_load + E_int) + E_stored - E_stored(0)`. This holds
/// where `v_base` is the integral of `a_base` (a consistent base motion); a
/// `v_base` set out of line with `a_base` moves `E_stored` by the kinetic
/// energy it implies, with no work done.
fn input_energy<T: Scalar>(p: &Params<T>, q: &[T; Quantity::COUNT], stored_at_start: Option<f64>) -> T {
    let Some(start) = stored_at_start else {
        return T::constant(0.0);
    };
    let dissipated = if p.k_e.value() == 0.0 {
        // No EMF: no current and no damping.
        T::constant(0.0)
    } else {
        p.k_t / p.k_e * (q[Quantity::ELoad as usize] + q[Quantity::EInt as usize])
    };
    dissipated + stored_energy(p, q) - T::constant(start)
}

impl BallScrewEhsa {
    pub fn harvester(&self) -> &Harvester {
        &self.harvester
    }

    /// The extended state at the start, from the parameters and inputs as
    /// they stand.
    fn initial_extended(&self) -> ExtendedHarvester {
        let h = &self.harvester;
        let mut x = ExtendedHarvester::new(*h.params(), self.ext, h.inputs.r_load, h.time);
        x.v_base = h.inputs.v_base;
        let [a1, a2] = h.input_rates.a_base;
        x.a_base = [h.inputs.a_base, a1, a2];
        x.reclassify();
        x
    }

    /// `f` of the extended state now: the stepper's once initialization has
    /// ended; before, with any extension on and the values consistent, the
    /// start that initialization would make (so that Initialization Mode
    /// shows the extended outputs, not the linear model's); else `None`.
    fn with_extended<R>(&self, f: impl FnOnce(&ExtendedHarvester) -> R) -> Option<R> {
        if let Some(x) = &self.extended {
            return Some(f(x));
        }
        if self.ext.is_off() || self.ext.check().is_err() {
            return None;
        }
        Some(f(&self.initial_extended()))
    }

    /// Every reported quantity now: the paper's map, or with the
    /// extensions the extended state's (docs/model-notes.md, Sect. 9).
    fn quantities(&self) -> [f64; Quantity::COUNT] {
        let q = self.harvester.quantities();
        self.with_extended(|x| Self::extended_quantities(q, x)).unwrap_or(q)
    }

    /// The extended regime's quantities over the paper's map `q`.
    fn extended_quantities(mut q: [f64; Quantity::COUNT], x: &ExtendedHarvester) -> [f64; Quantity::COUNT] {
        // z, v, E_load and E_int are mirrored into the harvester, and the
        // parameter-only quantities are the paper's (c_eq that of its
        // linear model); the rest is the extended regime's.
        let p = &x.params;
        let s = x.snapshot();
        let current = s.current;
        let a_body = s.acceleration + s.base_acceleration;
        let f_base = -p.m * a_body;
        // The battery's circuit has no R_load in it.
        let r_load = if x.ext.load_type == 2 { 0.0 } else { x.r_load };
        q[Quantity::A as usize] = s.acceleration;
        q[Quantity::VBody as usize] = x.v + s.base_velocity;
        q[Quantity::ABody as usize] = a_body;
        q[Quantity::VEmf as usize] = s.emf;
        q[Quantity::Current as usize] = current;
        q[Quantity::VLoad as usize] = current * r_load;
        q[Quantity::FB as usize] = f_base - p.k * x.z - s.f_stop;
        q[Quantity::FBase as usize] = f_base;
        q[Quantity::PLoad as usize] = current * current * r_load;
        q[Quantity::PInt as usize] = current * current * p.r_int;
        q
    }

    fn quantity(&self, which: Quantity) -> f64 {
        self.quantities()[which as usize]
    }

    /// The value of an energy output now.
    fn energy(&self, which: Energy) -> f64 {
        let extended = self.with_extended(|x| {
            let e = &x.energies;
            match which {
                // Model Exchange integrates the losses; the work in is
                // their balance (in Co-Simulation, integrated of its own).
                Energy::In if self.model_exchange => x.balance(self.stored_at_start.unwrap_or(0.0)),
                Energy::In => e.e_in,
                Energy::Friction => e.e_friction,
                Energy::Stop => e.e_stop,
                Energy::Diode => e.e_diode,
                Energy::Bat => e.e_bat,
                Energy::Stored => x.stored_energy(),
            }
        });
        if let Some(value) = extended {
            return value;
        }
        let p = self.harvester.params();
        let held = &self.held;
        match which {
            // Model Exchange's loss states, held at 0 by the importer: in
            // the balance all the same.
            Energy::In => {
                input_energy(p, &self.harvester.quantities(), self.stored_at_start)
                    + (held.friction + held.stop + held.diode + held.bat)
            }
            Energy::Stored => stored_energy(p, &self.harvester.quantities()),
            // Nothing of the paper's model loses energy there.
            Energy::Friction => held.friction,
            Energy::Stop => held.stop,
            Energy::Diode => held.diode,
            Energy::Bat => held.bat,
        }
    }

    /// Writes a Model Exchange state: to the harvester and, with the
    /// extensions on, to the extended state (or to the held ones).
    fn set_state(&mut self, which: Slot, value: f64) {
        let h = &mut self.harvester;
        let x = self.extended.as_deref_mut();
        match which {
            Q(Quantity::Z) => {
                h.z = value;
                x.into_iter().for_each(|x| x.z = value);
            }
            Q(Quantity::V) => {
                h.v = value;
                x.into_iter().for_each(|x| x.v = value);
            }
            Q(Quantity::ELoad) => {
                h.e_load = value;
                x.into_iter().for_each(|x| x.energies.e_load = value);
            }
            Q(Quantity::EInt) => {
                h.e_int = value;
                x.into_iter().for_each(|x| x.energies.e_int = value);
            }
            other => {
                let held = &mut self.held;
                let (held, extended) = match (other, x) {
                    (Slot::CoilCurrent, x) => (&mut held.current, x.map(|x| &mut x.current)),
                    (Slot::Energy(Energy::Friction), x) => (&mut held.friction, x.map(|x| &mut x.energies.e_friction)),
                    (Slot::Energy(Energy::Stop), x) => (&mut held.stop, x.map(|x| &mut x.energies.e_stop)),
                    (Slot::Energy(Energy::Diode), x) => (&mut held.diode, x.map(|x| &mut x.energies.e_diode)),
                    (Slot::Energy(Energy::Bat), x) => (&mut held.bat, x.map(|x| &mut x.energies.e_bat)),
                    _ => return,
                };
                *extended.unwrap_or(held) = value;
            }
        }
    }

    fn coil_current(&self) -> f64 {
        self.with_extended(|x| x.current).unwrap_or(self.held.current)
    }

    /// A rate of the extended state (Model Exchange's derivatives): 0 with
    /// the extensions off, where nothing of these moves.
    fn rate(&self, which: Slot) -> f64 {
        Self::rate_of(self.rates(), which)
    }

    fn rates(&self) -> Option<Rates> {
        self.with_extended(ExtendedHarvester::rates)
    }

    fn rate_of(rates: Option<Rates>, which: Slot) -> f64 {
        rates.map_or(0.0, |r| match which {
            Slot::CoilRate => r.current,
            Slot::Power(Energy::Friction) => r.friction,
            Slot::Power(Energy::Stop) => r.stop,
            Slot::Power(Energy::Diode) => r.diode,
            Slot::Power(Energy::Bat) => r.bat,
            _ => 0.0,
        })
    }

    /// The event indicators: the exit guards of the current regime.
    fn guards(&self) -> [f64; EXIT_SLOTS] {
        self.with_extended(ExtendedHarvester::exit_guards)
            .unwrap_or([-1.0; EXIT_SLOTS])
    }

    /// The inputs as set, into the extended state too.
    fn pass_inputs(&mut self) {
        let u = &self.harvester.inputs;
        if let Some(x) = self.extended.as_deref_mut() {
            (x.r_load, x.v_base, x.a_base[0]) = (u.r_load, u.v_base, u.a_base);
        }
    }

    /// Model Exchange's event: the regime follows the state the importer
    /// reached (`fmi2NewDiscreteStates`).
    fn update_regime(&mut self) -> bool {
        let fresh = std::mem::take(&mut self.fresh);
        let Some(x) = self.extended.as_deref_mut() else {
            return false;
        };
        if fresh {
            x.reclassify();
        }
        let changed = x.event();
        (self.harvester.z, self.harvester.v) = (x.z, x.v);
        changed
    }

    /// The `mode` output: 0 for the paper's model, which has one regime.
    fn mode(&self) -> i32 {
        self.with_extended(|x| x.regime.code()).unwrap_or(0)
    }

    /// A step of the extended stepper, from the inputs as the importer left
    /// them; refused (nothing changed) beyond the stepper's longest step.
    #[cold]
    #[inline(never)]
    fn step_extended(&mut self, time: f64, step: f64) -> Step {
        let h = &mut self.harvester;
        let Some(x) = self.extended.as_mut() else {
            return Step::Error("no extended state".into());
        };
        let longest = x.max_step();
        if step > longest {
            return Step::Discard(format!(
                "with the extensions on a step is at most {longest:.6e} s (the extended stepper's piece budget); \
                 a step of {step} s was not taken: take shorter steps"
            ));
        }
        x.r_load = h.inputs.r_load;
        x.v_base = h.inputs.v_base;
        let [a1, a2] = h.input_rates.a_base;
        x.a_base = [h.inputs.a_base, a1, a2];
        x.time = time;
        if self.fresh {
            x.reclassify();
            self.fresh = false;
        }
        x.step(step);
        h.advance_inputs(step);
        h.time += step;
        (h.z, h.v) = (x.z, x.v);
        (h.e_load, h.e_int) = (x.energies.e_load, x.energies.e_int);
        // The extended state beyond the mirrored z, v, E_load, E_int (which
        // check_state checks); here, off the linear path.
        let e = &x.energies;
        // x * 0 is 0 for a finite x and NaN otherwise: one branch for all.
        let extended = [x.current, x.v_base, e.e_in, e.e_friction, e.e_stop, e.e_diode, e.e_bat];
        if extended.iter().fold(0.0, |sum, y| sum + y * 0.0) != 0.0 {
            return Step::Error("the extended state holds a non-finite number".into());
        }
        Step::Ok
    }

    fn check_input_derivative(&self, var: &Row<Self>, order: usize, value: f64) -> Result<(), String> {
        match var.tag {
            R_LOAD if value != 0.0 => Err(format!(
                "R_load is held constant over a step: its derivative of order {order} must be 0, not {value}"
            )),
            _ => Ok(()),
        }
    }

    fn set_input_derivative(&mut self, var: &Row<Self>, order: usize, value: f64) {
        if let In(i) = var.tag {
            self.harvester.input_rates.get_mut(i)[order - 1] = value;
        }
    }

    fn output_derivative(&self, var: &Row<Self>, _order: usize) -> f64 {
        match var.tag {
            Q(q) => self.harvester.quantity_rates()[q as usize],
            Slot::Energy(which @ (Energy::In | Energy::Stored)) => {
                let q = self.harvester.quantities();
                let base_velocity = q[Quantity::VBody as usize] - q[Quantity::V as usize];
                // The base's power -F_base y', less the damping's for the store.
                let input_power = -q[Quantity::FBase as usize] * base_velocity;
                let v = q[Quantity::V as usize];
                match which {
                    Energy::In => input_power,
                    _ => input_power - q[Quantity::CEq as usize] * v * v,
                }
            }
            _ => 0.0,
        }
    }

    /// `fmi2GetDirectionalDerivative`: the paper's model by forward-mode
    /// duals, exact; with the extensions on by central differences.
    fn any_directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) {
        if self.with_extended(|_| ()).is_none() {
            return self.directional_derivative(unknowns, knowns, seed, out);
        }
        self.central_differences(unknowns, knowns, seed, out);
    }

    /// With the extensions on, in the regime that holds (the equations an
    /// integrator sees between events): each seeded known moved by
    /// +-1e-5 of its magnitude (at least its nominal, or 1), the unknowns
    /// read at both, and the state put back bit for bit. In a regime the
    /// outputs and rates are polynomials of degree at most 2 in the states
    /// and in `y_base`, `v_base`, `a_base`, so their central differences are
    /// exact but for rounding (about 1e-11 of the values over the move);
    /// `R_load` and the parameters (Initialization Mode) enter rationally:
    /// a truncation of about 1e-10 relative.
    fn central_differences(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) {
        const MOVE: f64 = 1e-5;
        const CHUNK: usize = VARIABLES.len();
        let table = Self::variables();
        let saved = Saved::of(self);
        out.fill(0.0);
        let (mut plus, mut minus) = ([0.0; CHUNK], [0.0; CHUNK]);
        for (&k, &s) in knowns.iter().zip(seed) {
            let known = &table[k as usize];
            let set = match (known.state, known.access) {
                (Some(state), _) => state.set,
                (None, fmu_framework::Access::Real { set: Some(set), .. }) => set,
                _ => continue,
            };
            if s == 0.0 {
                continue;
            }
            let value = known.value(self);
            let step = MOVE * value.abs().max(known.state.map_or(1.0, |state| state.nominal));
            let (high, low) = (value + step, value - step);
            for (start, chunk) in unknowns.chunks(CHUNK).enumerate() {
                let n = chunk.len();
                set(self, high);
                self.get_reals(chunk, &mut plus[..n]);
                saved.restore(self);
                set(self, low);
                self.get_reals(chunk, &mut minus[..n]);
                saved.restore(self);
                for (o, (p, m)) in out[start * CHUNK..].iter_mut().zip(plus.iter().zip(&minus)).take(n) {
                    *o += s * (p - m) / (high - low);
                }
            }
        }
    }

    /// `fmi2GetRealOutputDerivatives`: the paper's model's exact rates; with
    /// the extensions on, the current regime's by a central difference
    /// along the motion.
    fn any_output_derivative(&mut self, var: &Row<Self>, order: usize) -> f64 {
        if self.extended.is_none() {
            return self.output_derivative(var, order);
        }
        self.rate_along_the_motion(var)
    }

    /// The time, the state (by its rates in the regime, the energies by
    /// their powers) and the inputs (by their rates) moved together by
    /// +-1e-5 / w seconds, the output read at both, the state put back bit
    /// for bit. The state enters a regime's outputs as a polynomial of
    /// degree at most 2, which the difference takes exactly; the time
    /// enters through the sine, whose truncation `(w dt)^2 / 6` is 2e-11.
    fn rate_along_the_motion(&mut self, var: &Row<Self>) -> f64 {
        let Some(x) = self.extended.as_deref() else {
            return 0.0;
        };
        let rates = x.rates();
        let w = self.harvester.params().excitation_pulsation().max(1.0);
        let dt = 1e-5 / w;
        let saved = Saved::of(self);
        let y_rate = self.harvester.input_rates.get(Input::YBase)[0];
        let at = |m: &mut Self, dt: f64| {
            saved.restore(m);
            let h = &mut m.harvester;
            let x = m.extended.as_deref_mut().expect("extended");
            x.time += dt;
            x.z += dt * rates.velocity;
            x.v += dt * rates.acceleration;
            x.current += dt * rates.current;
            x.v_base += dt * rates.base_velocity;
            x.a_base[0] += dt * rates.base_acceleration;
            let e = &mut x.energies;
            e.e_in += dt * rates.input;
            e.e_load += dt * rates.load;
            e.e_int += dt * rates.internal;
            e.e_friction += dt * rates.friction;
            e.e_stop += dt * rates.stop;
            e.e_diode += dt * rates.diode;
            e.e_bat += dt * rates.bat;
            h.time = x.time;
            (h.z, h.v, h.e_load, h.e_int) = (x.z, x.v, e.e_load, e.e_int);
            (h.inputs.v_base, h.inputs.a_base) = (x.v_base, x.a_base[0]);
            h.inputs.y_base += dt * y_rate;
            var.value(m)
        };
        let (plus, minus) = (at(self, dt), at(self, -dt));
        saved.restore(self);
        (plus - minus) / (2.0 * dt)
    }

    fn directional_derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) {
        // One forward-mode pass: every known carries its seed.
        let table = Self::variables();
        let seed_of = |slot: Slot| {
            knowns
                .iter()
                .zip(seed)
                .filter(|(k, _)| table[**k as usize].tag == slot)
                .map(|(_, s)| s)
                .sum::<f64>()
        };
        let h = &self.harvester;
        let params = h.params().map(|id, x| Dual::new(x, seed_of(P(id))));
        let inputs = h.inputs.map(|id, x| Dual::new(x, seed_of(In(id))));
        // The state depends on z0 and v0 only before the first step, which is
        // the only time the framework lets parameters be knowns; in Model
        // Exchange the states are knowns themselves.
        let at = Point {
            time: h.time,
            elapsed: h.time - h.start_time,
            z: Dual::new(h.z, seed_of(P(Param::Z0)) + seed_of(Q(Quantity::Z))),
            v: Dual::new(h.v, seed_of(P(Param::V0)) + seed_of(Q(Quantity::V))),
            e_load: Dual::new(h.e_load, seed_of(Q(Quantity::ELoad))),
            e_int: Dual::new(h.e_int, seed_of(Q(Quantity::EInt))),
        };
        let q = evaluate(&params, &inputs, &at);
        for (vr, value) in unknowns.iter().zip(out) {
            *value = match table[*vr as usize].tag {
                Q(id) => q[id as usize].du,
                // The held loss states enter the balance with weight 1.
                Slot::Energy(Energy::In) => {
                    input_energy(&params, &q, self.stored_at_start).du
                        + [Energy::Friction, Energy::Stop, Energy::Diode, Energy::Bat]
                            .map(|loss| seed_of(Slot::Energy(loss)))
                            .iter()
                            .sum::<f64>()
                }
                // The held states, each its own.
                slot @ (Slot::Energy(Energy::Friction | Energy::Stop | Energy::Diode | Energy::Bat)
                | Slot::CoilCurrent) => seed_of(slot),
                Slot::Energy(Energy::Stored) => stored_energy(&params, &q).du,
                _ => 0.0,
            };
        }
    }
}

impl Model for BallScrewEhsa {
    type Tag = Slot;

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
        documentation: DOCUMENTATION,
        variable_step_size: true,
    };

    fn variables() -> &'static [Row<Self>] {
        &VARIABLES
    }

    fn new() -> Self {
        Self {
            harvester: Harvester::new(Params::PAPER, Inputs::PAPER, 0.0),
            ext: Extensions::OFF,
            stored_at_start: None,
            extended: None,
            fresh: false,
            model_exchange: false,
            held: Held::default(),
        }
    }

    fn get_reals(&self, vrs: &[u32], out: &mut [f64]) {
        // The output map once for all the quantities asked for.
        let table = Self::variables();
        let (mut quantities, mut guards, mut rates) = (None, None, None);
        for (&vr, value) in vrs.iter().zip(out) {
            let var = &table[vr as usize];
            *value = match var.tag {
                Q(id) => quantities.get_or_insert_with(|| self.quantities())[id as usize],
                Slot::Guard(slot) => guards.get_or_insert_with(|| self.guards())[slot],
                which @ (Slot::Power(_) | Slot::CoilRate) => {
                    Self::rate_of(*rates.get_or_insert_with(|| self.rates()), which)
                }
                _ => var.value(self),
            };
        }
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        // The values one by one passed the table's rules; here what they
        // must be together (F_s >= F_c, k_stop > 0 with end stops, ...).
        self.ext.check()?;
        self.extended = None;
        if !self.ext.is_off() {
            self.extended = Some(Box::new(self.initial_extended()));
            self.fresh = true;
        }
        self.stored_at_start = Some(stored_energy(self.harvester.params(), &self.harvester.quantities()));
        Ok(())
    }

    fn start(&mut self, start_time: f64) {
        self.harvester.restart(start_time);
        self.stored_at_start = None;
        self.extended = None;
    }

    fn time(&self) -> f64 {
        self.harvester.time
    }

    fn do_step(&mut self, time: f64, step: f64) -> Step {
        self.harvester.time = time;
        if self.extended.is_some() {
            return self.step_extended(time, step);
        }
        self.harvester.step(step);
        Step::Ok
    }

    fn enter_model_exchange(&mut self) -> Result<(), String> {
        // With the extensions on, the importer integrates the regime's
        // rates and locates its exits by the event indicators.
        self.model_exchange = true;
        Ok(())
    }

    fn check_state(&self) -> Result<(), String> {
        let h = &self.harvester;
        // A step clears the input derivatives and leaves the start time: the
        // state it moves is this. x * 0 is 0 for a finite x and NaN
        // otherwise: one branch for all, since this runs after every step.
        let moved = [h.time, h.z, h.v, h.e_load, h.e_int];
        if moved.iter().fold(0.0, |sum, x| sum + x * 0.0) != 0.0 {
            return Err("the state holds a non-finite number".into());
        }
        Ok(())
    }

    fn check_restored(&self) -> Result<(), String> {
        let h = &self.harvester;
        let rates_finite = Input::ALL
            .into_iter()
            .flat_map(|i| h.input_rates.get(i))
            .chain([h.start_time])
            .all(f64::is_finite);
        // A carried phase is a point on the unit circle (to rounding).
        let phase_finite = h.phase.is_none_or(|p| {
            [p.time, p.sin, p.cos].iter().all(|x| x.is_finite()) && (p.sin * p.sin + p.cos * p.cos - 1.0).abs() < 1e-9
        });
        if !(rates_finite && phase_finite) {
            return Err("the state holds a non-finite number".into());
        }
        // An extended state belongs to these parameters and this time.
        if let Some(x) = &self.extended
            && (x.ext != self.ext || x.params != *h.params() || x.time.to_bits() != h.time.to_bits())
        {
            return Err("the extended state does not belong to the parameters and time it was saved with".into());
        }
        // A step adds the integral of a square and moves time forward.
        if !self.stored_at_start.is_none_or(f64::is_finite) {
            return Err("the state holds a non-finite number".into());
        }
        if h.e_load < 0.0 || h.e_int < 0.0 || h.time < h.start_time {
            return Err("the state has negative energy or a time before its start".into());
        }
        self.check_state()
    }

    const INPUT_DERIVATIVES: Option<InputDerivatives<Self>> = Some(InputDerivatives {
        max_order: MAX_INPUT_DERIVATIVE_ORDER,
        check: Self::check_input_derivative,
        set: Self::set_input_derivative,
    });
    const OUTPUT_DERIVATIVES: Option<OutputDerivatives<Self>> = Some(OutputDerivatives {
        max_order: 1,
        get: Self::any_output_derivative,
    });
    const DIRECTIONAL_DERIVATIVE: Option<DirectionalDerivative<Self>> = Some(Self::any_directional_derivative);
    /// Every extension on, at values that switch regimes many times a
    /// second (the rod sticks, hits its 0.5-mm stops, the bridge opens and
    /// closes into the battery, the power through the gearhead and screw
    /// turns), and the bridge into the resistor behind
    /// the coil: the conformance suite runs its allocation, thread and
    /// FMU-state checks in each (tests/extensions.rs checks they switch).
    const CONFIGURATIONS: &'static [Configuration] = &[
        Configuration {
            name: "all extensions on",
            values: &[
                ("F_c", 300.0),
                ("F_s", 400.0),
                ("c_v", 50.0),
                ("stroke_max", 0.0005),
                ("k_stop", 1e6),
                ("c_stop", 500.0),
                ("load_type", 2.0),
                // A 1-V battery, so that the bridge conducts at the
                // strokes the friction leaves (13 mm/s).
                ("V_bat", 1.0),
                ("L_coil", 0.01),
                ("efficiency_model", 1.0),
            ],
        },
        Configuration {
            name: "diode bridge into the resistor, coil",
            values: &[("load_type", 1.0), ("L_coil", 0.01)],
        },
    ];
    // The excitation is a function of time; nothing in the model is not smooth.
    const MODEL_EXCHANGE: Option<ModelExchange<Self>> = Some(ModelExchange {
        set_time: |e, t| {
            e.harvester.time = t;
            if let Some(x) = e.extended.as_deref_mut() {
                x.time = t;
            }
        },
        next_time_event: |_| None,
        event_indicators: &[
            "exit_guard_1",
            "exit_guard_2",
            "exit_guard_3",
            "exit_guard_4",
            "exit_guard_5",
            "exit_guard_6",
            "exit_guard_7",
            "exit_guard_8",
        ],
        update_discrete_states: Self::update_regime,
    });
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
<p>In Model Exchange the importer's solver integrates the states <code>z</code>, <code>v</code>,
<code>E_load</code> and <code>E_int</code> from their derivatives <code>v</code>, <code>a</code>,
<code>P_load</code> and <code>P_int</code>; the sine is evaluated at the time of
<code>fmi2SetTime</code>, and <code>fmi2GetDirectionalDerivative</code> gives the exact Jacobian.</p>
<h3>Extensions (opt-in, all off by default)</h3>
<p>Friction at the rod (<code>F_c</code> Coulomb, <code>F_s</code> static with sticking as a
regime, <code>c_v</code> viscous), end stops (<code>stroke_max</code>, <code>k_stop</code>,
<code>c_stop</code>; the stop force never pulls), a diode bridge into <code>R_load</code> or a
battery (<code>load_type</code>, <code>V_d</code>, <code>V_bat</code>, <code>R_bat</code>) and a
coil inductance <code>L_coil</code>, and the power-flow efficiency model
(<code>efficiency_model = 1</code>: lossless kinematics <code>w_s = z' / d</code>,
<code>w_m = k_g w_s</code>, <code>V_emf = k_e w_m</code>; the gearhead passes
<code>k_g T_m / &eta;_g</code> while the power flows toward the generator and
<code>k_g T_m &eta;_g_back</code> while the rotor drives back, the screw likewise with
<code>&eta;_b</code>, <code>&eta;_b_back</code>; each of the four directions is a linear
regime, switched where the motor's or the screw's torque changes sign against the velocity; at
zero power, stuck, the transmission is lossless). With any of them on, each regime is still a matrix
exponential and the switches between regimes are located on the exact solution (to about
1e-13 s). <code>E_in = &int; -F_base y' dt</code> is balanced by <code>E_load + E_int +
E_friction + E_stop + E_diode + E_bat + E_stored - E_stored(0)</code> (with
<code>k_t = k_e</code>); <code>mode</code> says which regime holds (0 without extensions).
With extensions on, Model Exchange integrates the regime's rates, with the coil current
<code>I_coil</code> and the losses as states, and its event indicators
<code>exit_guard_1</code> to <code>exit_guard_8</code> are the guards of the regime's exits: at
an event the regime switches (a stuck rod's velocity is set to 0). With extensions on,
<code>fmi2GetDirectionalDerivative</code> gives the current regime's derivatives by central
differences (exact but for rounding in the states and the continuous inputs, in which a
regime's outputs are at most quadratic; about 1e-10 relative in <code>R_load</code>), and
<code>fmi2GetRealOutputDerivatives</code> its rates by a central difference along the
motion.</p>
<h3>Using it</h3>
<p>With the start values this is the paper's headline case (hard spring, 24 kg, 10 mm at 6.81 Hz,
490 &Omega;). Set <code>A = 0</code> and drive <code>y_base</code>, <code>v_base</code>,
<code>a_base</code> from a vehicle model to use it as a suspension strut; <code>F_base</code>
is the force it returns to the wheel.</p>
"#;
