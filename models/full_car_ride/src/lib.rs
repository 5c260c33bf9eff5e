//! FullCarRide as an FMU: the 7-DOF ride model of a car (body heave, pitch
//! and roll, four unsprung masses on their tyres) on a road with two tracks,
//! the rear wheels a wheelbase behind the front ones. Four strut ports, one
//! per corner (`fl`, `fr`, `rl`, `rr`): the strut force in, the hub and the
//! body corner motion out. Its own `cdylib`, from the same framework; the
//! physics is `ehsa_physics::full_car`, stepped exactly by
//! `ehsa_physics::multi_input`.

#![forbid(unsafe_code)]

use ehsa_physics::full_car::{self, Body, DOF, FullCar, Sides, Strut, Tracks};
use ehsa_physics::multi_input::{LinearForce, MultiInputSystem};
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

fmu_framework::export_fmi2!(FullCarRide);
fmu_framework::export_fmi3!(FullCarRide);

/// What the getters and derivatives need to know of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    /// A parameter (acts through the matrices or the road).
    Other,
    /// The strut force input of a corner.
    Force(usize),
    /// Coordinate `k` of `q` (0-2 body, 3-6 hubs), differentiated `order` times.
    Coordinate(usize, u8),
    /// The body corner above wheel `i`, differentiated `order` times.
    Corner(usize, u8),
    /// The stroke of corner `i`, differentiated `order` times.
    Stroke(usize, u8),
    RoadHeight(usize),
    Tyre(usize),
    Distance,
    /// The start value of entry `k` of `[q, q']` (a parameter).
    Initial(usize),
}
use Tag::*;

/// Road kinds of the `road` parameter.
pub const ROAD_FLAT: i32 = 0;
pub const ROAD_BUMP: i32 = 1;
pub const ROAD_SINE: i32 = 2;
pub const ROAD_ISO8608: i32 = 3;

/// A Real parameter: fixed, so setting it rebuilds the system and restarts the run.
macro_rules! param {
    ($($path:ident).+) => {
        Field {
            get: |q| q.settings.$($path).+,
            set: |q, x| {
                q.settings.$($path).+ = x;
                q.parameters_changed();
            },
        }
    };
}

/// A tyre parameter, the same on all four wheels.
macro_rules! tyre {
    ($field:ident) => {
        Field {
            get: |q| q.settings.car.wheel_front.$field,
            set: |q, x| {
                q.settings.car.wheel_front.$field = x;
                q.settings.car.wheel_rear.$field = x;
                q.parameters_changed();
            },
        }
    };
}

/// The start value of entry `k` of the state `[q, q']`: it moves the state
/// at the start time only (the matrices do not depend on it, so no rebuild).
macro_rules! initial {
    ($name:literal, $unit:literal, $k:literal, $what:literal) => {
        Variable::parameter(
            $name,
            $unit,
            0.0,
            Finite,
            Field {
                get: |q| q.settings.initial[$k],
                set: |q, x| {
                    q.settings.initial[$k] = x;
                    q.start(q.start_time);
                },
            },
            Initial($k),
            concat!(
                $what,
                " at the start time, from static equilibrium (0: the car starts at rest in equilibrium)"
            ),
        )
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

/// Everything the accelerations depend on: every state and every input.
const ALL: &[&str] = &[
    "heave",
    "pitch",
    "roll",
    "y_hub_fl",
    "y_hub_fr",
    "y_hub_rl",
    "y_hub_rr",
    "heave_rate",
    "pitch_rate",
    "roll_rate",
    "v_hub_fl",
    "v_hub_fr",
    "v_hub_rl",
    "v_hub_rr",
    "F_strut_fl",
    "F_strut_fr",
    "F_strut_rl",
    "F_strut_rr",
];

pub static VARIABLES: [Row<FullCarRide>; 98] = {
    let d = Settings::DEFAULT;
    [
        Variable::parameter(
            "m_s",
            "kg",
            d.car.body.mass,
            Positive,
            param!(car.body.mass),
            Other,
            "Sprung (body) mass",
        ),
        Variable::parameter(
            "I_pitch",
            "kg.m2",
            d.car.body.pitch_inertia,
            Positive,
            param!(car.body.pitch_inertia),
            Other,
            "Pitch moment of inertia of the body about its centre of gravity",
        ),
        Variable::parameter(
            "I_roll",
            "kg.m2",
            d.car.body.roll_inertia,
            Positive,
            param!(car.body.roll_inertia),
            Other,
            "Roll moment of inertia of the body about its centre of gravity",
        ),
        Variable::parameter(
            "a",
            "m",
            d.car.body.a,
            Positive,
            param!(car.body.a),
            Other,
            "Centre of gravity to front axle",
        ),
        Variable::parameter(
            "b",
            "m",
            d.car.body.b,
            Positive,
            param!(car.body.b),
            Other,
            "Centre of gravity to rear axle (wheelbase a + b)",
        ),
        Variable::parameter(
            "track_front",
            "m",
            d.car.body.track_front,
            Positive,
            param!(car.body.track_front),
            Other,
            "Front track width",
        ),
        Variable::parameter(
            "track_rear",
            "m",
            d.car.body.track_rear,
            Positive,
            param!(car.body.track_rear),
            Other,
            "Rear track width",
        ),
        Variable::parameter(
            "m_u_front",
            "kg",
            d.car.wheel_front.m_u,
            Positive,
            param!(car.wheel_front.m_u),
            Other,
            "Unsprung mass of each front corner",
        ),
        Variable::parameter(
            "m_u_rear",
            "kg",
            d.car.wheel_rear.m_u,
            Positive,
            param!(car.wheel_rear.m_u),
            Other,
            "Unsprung mass of each rear corner",
        ),
        Variable::parameter(
            "k_t",
            "N/m",
            d.car.wheel_front.k_t,
            Positive,
            tyre!(k_t),
            Other,
            "Tyre vertical stiffness (all four)",
        ),
        Variable::parameter(
            "c_t",
            "N.s/m",
            d.car.wheel_front.c_t,
            NonNegative,
            tyre!(c_t),
            Other,
            "Tyre damping (all four; 0 for the Zuo-Zhang closed form)",
        ),
        Variable::parameter(
            "k_s_front",
            "N/m",
            d.car.strut_front.k,
            NonNegative,
            param!(car.strut_front.k),
            Other,
            "Passive spring in each front strut, beside F_strut (0 when the harvester brings its own spring)",
        ),
        Variable::parameter(
            "k_s_rear",
            "N/m",
            d.car.strut_rear.k,
            NonNegative,
            param!(car.strut_rear.k),
            Other,
            "Passive spring in each rear strut, beside F_strut",
        ),
        Variable::parameter(
            "c_s_front",
            "N.s/m",
            d.car.strut_front.c,
            NonNegative,
            param!(car.strut_front.c),
            Other,
            "Passive damper in each front strut, beside F_strut (0 when the harvester damps)",
        ),
        Variable::parameter(
            "c_s_rear",
            "N.s/m",
            d.car.strut_rear.c,
            NonNegative,
            param!(car.strut_rear.c),
            Other,
            "Passive damper in each rear strut, beside F_strut",
        ),
        Variable::parameter(
            "speed",
            "m/s",
            d.speed,
            Positive,
            param!(speed),
            Other,
            "Vehicle speed (72 km/h by default)",
        ),
        Variable::parameter(
            "coherence_decay",
            "1",
            d.coherence_decay,
            NonNegative,
            param!(coherence_decay),
            Other,
            "ISO 8608 tracks = 1: coherency exp(-coherence_decay n track_front) of the two tracks (0: identical tracks)",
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
            "Distance from the front axle's start to the bump",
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
            "road",
            d.road,
            0,
            3,
            integer_param!(road),
            Other,
            "Road: 0 flat, 1 bump, 2 sine, 3 ISO 8608 random (two tracks)",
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
            "Seed of the ISO 8608 road's random frequencies and phases",
        ),
        Variable::integer_parameter(
            "tracks",
            d.tracks,
            0,
            1,
            integer_param!(tracks),
            Other,
            "ISO 8608 tracks: 0 independent, 1 coherent (coherence_decay)",
        ),
        Variable::integer_parameter(
            "road_sides",
            d.road_sides,
            0,
            2,
            integer_param!(road_sides),
            Other,
            "Tracks the bump or sine is on: 0 both, 1 left only, 2 right only",
        ),
        Variable::integer_parameter(
            "iso_count",
            d.iso_count,
            1,
            100_000,
            integer_param!(iso_count),
            Other,
            "Number of cosines of each ISO 8608 track",
        ),
        Variable::input(
            "F_strut_fl",
            Continuous,
            "N",
            0.0,
            Finite,
            Field {
                get: |q| q.force[0],
                set: |q, x| q.force[0] = x,
            },
            Force(0),
            "Strut force on the front left hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)",
        ),
        Variable::input(
            "F_strut_fr",
            Continuous,
            "N",
            0.0,
            Finite,
            Field {
                get: |q| q.force[1],
                set: |q, x| q.force[1] = x,
            },
            Force(1),
            "Strut force on the front right hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)",
        ),
        Variable::input(
            "F_strut_rl",
            Continuous,
            "N",
            0.0,
            Finite,
            Field {
                get: |q| q.force[2],
                set: |q, x| q.force[2] = x,
            },
            Force(2),
            "Strut force on the rear left hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)",
        ),
        Variable::input(
            "F_strut_rr",
            Continuous,
            "N",
            0.0,
            Finite,
            Field {
                get: |q| q.force[3],
                set: |q, x| q.force[3] = x,
            },
            Force(3),
            "Strut force on the rear right hub, positive up; its reaction acts on the body corner (connect the harvester's F_base)",
        ),
        Variable::output(
            "heave",
            Continuous,
            "m",
            |q: &FullCarRide| q.x[0],
            Coordinate(0, 0),
            &[],
            "Body heave at the centre of gravity, up",
        )
        .state(|q, x| q.x[0] = x, 0.01),
        Variable::output(
            "heave_rate",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.x[7],
            Coordinate(0, 1),
            &["heave_rate"],
            "Rate of the heave",
        )
        .state(|q, x| q.x[7] = x, 0.1)
        .derivative_of("heave"),
        Variable::output(
            "heave_acc",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Coordinate(0, 2)),
            Coordinate(0, 2),
            ALL,
            "Acceleration of the heave",
        )
        .derivative_of("heave_rate"),
        Variable::output(
            "pitch",
            Continuous,
            "rad",
            |q: &FullCarRide| q.x[1],
            Coordinate(1, 0),
            &[],
            "Body pitch, nose up",
        )
        .state(|q, x| q.x[1] = x, 0.001),
        Variable::output(
            "pitch_rate",
            Continuous,
            "rad/s",
            |q: &FullCarRide| q.x[8],
            Coordinate(1, 1),
            &["pitch_rate"],
            "Rate of the pitch",
        )
        .state(|q, x| q.x[8] = x, 0.01)
        .derivative_of("pitch"),
        Variable::output(
            "pitch_acc",
            Continuous,
            "rad/s2",
            |q: &FullCarRide| q.output(Coordinate(1, 2)),
            Coordinate(1, 2),
            ALL,
            "Acceleration of the pitch",
        )
        .derivative_of("pitch_rate"),
        Variable::output(
            "roll",
            Continuous,
            "rad",
            |q: &FullCarRide| q.x[2],
            Coordinate(2, 0),
            &[],
            "Body roll, left side up",
        )
        .state(|q, x| q.x[2] = x, 0.001),
        Variable::output(
            "roll_rate",
            Continuous,
            "rad/s",
            |q: &FullCarRide| q.x[9],
            Coordinate(2, 1),
            &["roll_rate"],
            "Rate of the roll",
        )
        .state(|q, x| q.x[9] = x, 0.01)
        .derivative_of("roll"),
        Variable::output(
            "roll_acc",
            Continuous,
            "rad/s2",
            |q: &FullCarRide| q.output(Coordinate(2, 2)),
            Coordinate(2, 2),
            ALL,
            "Acceleration of the roll",
        )
        .derivative_of("roll_rate"),
        Variable::output(
            "y_hub_fl",
            Continuous,
            "m",
            |q: &FullCarRide| q.x[3],
            Coordinate(3, 0),
            &[],
            "Hub displacement, front left (connect to the harvester's y_base)",
        )
        .state(|q, x| q.x[3] = x, 0.01),
        Variable::output(
            "v_hub_fl",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.x[10],
            Coordinate(3, 1),
            &["v_hub_fl"],
            "Hub velocity, front left (connect to the harvester's v_base)",
        )
        .state(|q, x| q.x[10] = x, 0.1)
        .derivative_of("y_hub_fl"),
        Variable::output(
            "a_hub_fl",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Coordinate(3, 2)),
            Coordinate(3, 2),
            ALL,
            "Hub acceleration, front left (connect to the harvester's a_base)",
        )
        .derivative_of("v_hub_fl"),
        Variable::output(
            "x_body_fl",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Corner(0, 0)),
            Corner(0, 0),
            &["heave", "pitch", "roll"],
            "Displacement of the body corner above the front left wheel",
        ),
        Variable::output(
            "v_body_fl",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Corner(0, 1)),
            Corner(0, 1),
            &["heave_rate", "pitch_rate", "roll_rate"],
            "Velocity of the body corner, front left (the skyhook controller's body velocity)",
        ),
        Variable::output(
            "a_body_fl",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Corner(0, 2)),
            Corner(0, 2),
            ALL,
            "Acceleration of the body corner, front left",
        ),
        Variable::output(
            "stroke_fl",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Stroke(0, 0)),
            Stroke(0, 0),
            &["heave", "pitch", "roll", "y_hub_fl"],
            "Strut stroke, body corner minus hub, front left",
        ),
        Variable::output(
            "v_stroke_fl",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Stroke(0, 1)),
            Stroke(0, 1),
            &["heave_rate", "pitch_rate", "roll_rate", "v_hub_fl"],
            "Stroke velocity, front left",
        ),
        Variable::output(
            "r_road_fl",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(RoadHeight(0)),
            RoadHeight(0),
            &[],
            "Road height under the front left tyre",
        ),
        Variable::output(
            "F_tyre_fl",
            Continuous,
            "N",
            |q: &FullCarRide| q.output(Tyre(0)),
            Tyre(0),
            &["y_hub_fl", "v_hub_fl"],
            "Force of the road on the front left tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)",
        ),
        Variable::output(
            "y_hub_fr",
            Continuous,
            "m",
            |q: &FullCarRide| q.x[4],
            Coordinate(4, 0),
            &[],
            "Hub displacement, front right (connect to the harvester's y_base)",
        )
        .state(|q, x| q.x[4] = x, 0.01),
        Variable::output(
            "v_hub_fr",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.x[11],
            Coordinate(4, 1),
            &["v_hub_fr"],
            "Hub velocity, front right (connect to the harvester's v_base)",
        )
        .state(|q, x| q.x[11] = x, 0.1)
        .derivative_of("y_hub_fr"),
        Variable::output(
            "a_hub_fr",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Coordinate(4, 2)),
            Coordinate(4, 2),
            ALL,
            "Hub acceleration, front right (connect to the harvester's a_base)",
        )
        .derivative_of("v_hub_fr"),
        Variable::output(
            "x_body_fr",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Corner(1, 0)),
            Corner(1, 0),
            &["heave", "pitch", "roll"],
            "Displacement of the body corner above the front right wheel",
        ),
        Variable::output(
            "v_body_fr",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Corner(1, 1)),
            Corner(1, 1),
            &["heave_rate", "pitch_rate", "roll_rate"],
            "Velocity of the body corner, front right (the skyhook controller's body velocity)",
        ),
        Variable::output(
            "a_body_fr",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Corner(1, 2)),
            Corner(1, 2),
            ALL,
            "Acceleration of the body corner, front right",
        ),
        Variable::output(
            "stroke_fr",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Stroke(1, 0)),
            Stroke(1, 0),
            &["heave", "pitch", "roll", "y_hub_fr"],
            "Strut stroke, body corner minus hub, front right",
        ),
        Variable::output(
            "v_stroke_fr",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Stroke(1, 1)),
            Stroke(1, 1),
            &["heave_rate", "pitch_rate", "roll_rate", "v_hub_fr"],
            "Stroke velocity, front right",
        ),
        Variable::output(
            "r_road_fr",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(RoadHeight(1)),
            RoadHeight(1),
            &[],
            "Road height under the front right tyre",
        ),
        Variable::output(
            "F_tyre_fr",
            Continuous,
            "N",
            |q: &FullCarRide| q.output(Tyre(1)),
            Tyre(1),
            &["y_hub_fr", "v_hub_fr"],
            "Force of the road on the front right tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)",
        ),
        Variable::output(
            "y_hub_rl",
            Continuous,
            "m",
            |q: &FullCarRide| q.x[5],
            Coordinate(5, 0),
            &[],
            "Hub displacement, rear left (connect to the harvester's y_base)",
        )
        .state(|q, x| q.x[5] = x, 0.01),
        Variable::output(
            "v_hub_rl",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.x[12],
            Coordinate(5, 1),
            &["v_hub_rl"],
            "Hub velocity, rear left (connect to the harvester's v_base)",
        )
        .state(|q, x| q.x[12] = x, 0.1)
        .derivative_of("y_hub_rl"),
        Variable::output(
            "a_hub_rl",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Coordinate(5, 2)),
            Coordinate(5, 2),
            ALL,
            "Hub acceleration, rear left (connect to the harvester's a_base)",
        )
        .derivative_of("v_hub_rl"),
        Variable::output(
            "x_body_rl",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Corner(2, 0)),
            Corner(2, 0),
            &["heave", "pitch", "roll"],
            "Displacement of the body corner above the rear left wheel",
        ),
        Variable::output(
            "v_body_rl",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Corner(2, 1)),
            Corner(2, 1),
            &["heave_rate", "pitch_rate", "roll_rate"],
            "Velocity of the body corner, rear left (the skyhook controller's body velocity)",
        ),
        Variable::output(
            "a_body_rl",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Corner(2, 2)),
            Corner(2, 2),
            ALL,
            "Acceleration of the body corner, rear left",
        ),
        Variable::output(
            "stroke_rl",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Stroke(2, 0)),
            Stroke(2, 0),
            &["heave", "pitch", "roll", "y_hub_rl"],
            "Strut stroke, body corner minus hub, rear left",
        ),
        Variable::output(
            "v_stroke_rl",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Stroke(2, 1)),
            Stroke(2, 1),
            &["heave_rate", "pitch_rate", "roll_rate", "v_hub_rl"],
            "Stroke velocity, rear left",
        ),
        Variable::output(
            "r_road_rl",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(RoadHeight(2)),
            RoadHeight(2),
            &[],
            "Road height under the rear left tyre",
        ),
        Variable::output(
            "F_tyre_rl",
            Continuous,
            "N",
            |q: &FullCarRide| q.output(Tyre(2)),
            Tyre(2),
            &["y_hub_rl", "v_hub_rl"],
            "Force of the road on the rear left tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)",
        ),
        Variable::output(
            "y_hub_rr",
            Continuous,
            "m",
            |q: &FullCarRide| q.x[6],
            Coordinate(6, 0),
            &[],
            "Hub displacement, rear right (connect to the harvester's y_base)",
        )
        .state(|q, x| q.x[6] = x, 0.01),
        Variable::output(
            "v_hub_rr",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.x[13],
            Coordinate(6, 1),
            &["v_hub_rr"],
            "Hub velocity, rear right (connect to the harvester's v_base)",
        )
        .state(|q, x| q.x[13] = x, 0.1)
        .derivative_of("y_hub_rr"),
        Variable::output(
            "a_hub_rr",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Coordinate(6, 2)),
            Coordinate(6, 2),
            ALL,
            "Hub acceleration, rear right (connect to the harvester's a_base)",
        )
        .derivative_of("v_hub_rr"),
        Variable::output(
            "x_body_rr",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Corner(3, 0)),
            Corner(3, 0),
            &["heave", "pitch", "roll"],
            "Displacement of the body corner above the rear right wheel",
        ),
        Variable::output(
            "v_body_rr",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Corner(3, 1)),
            Corner(3, 1),
            &["heave_rate", "pitch_rate", "roll_rate"],
            "Velocity of the body corner, rear right (the skyhook controller's body velocity)",
        ),
        Variable::output(
            "a_body_rr",
            Continuous,
            "m/s2",
            |q: &FullCarRide| q.output(Corner(3, 2)),
            Corner(3, 2),
            ALL,
            "Acceleration of the body corner, rear right",
        ),
        Variable::output(
            "stroke_rr",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Stroke(3, 0)),
            Stroke(3, 0),
            &["heave", "pitch", "roll", "y_hub_rr"],
            "Strut stroke, body corner minus hub, rear right",
        ),
        Variable::output(
            "v_stroke_rr",
            Continuous,
            "m/s",
            |q: &FullCarRide| q.output(Stroke(3, 1)),
            Stroke(3, 1),
            &["heave_rate", "pitch_rate", "roll_rate", "v_hub_rr"],
            "Stroke velocity, rear right",
        ),
        Variable::output(
            "r_road_rr",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(RoadHeight(3)),
            RoadHeight(3),
            &[],
            "Road height under the rear right tyre",
        ),
        Variable::output(
            "F_tyre_rr",
            Continuous,
            "N",
            |q: &FullCarRide| q.output(Tyre(3)),
            Tyre(3),
            &["y_hub_rr", "v_hub_rr"],
            "Force of the road on the rear right tyre, k_t (r - y) + c_t (r' - y'), positive up (static load excluded)",
        ),
        Variable::output(
            "x_road",
            Continuous,
            "m",
            |q: &FullCarRide| q.output(Distance),
            Distance,
            &[],
            "Distance travelled by the front axle",
        ),
        initial!("heave_0", "m", 0, "Body heave"),
        initial!("pitch_0", "rad", 1, "Body pitch"),
        initial!("roll_0", "rad", 2, "Body roll"),
        initial!("y_hub_fl_0", "m", 3, "Hub displacement, front left,"),
        initial!("y_hub_fr_0", "m", 4, "Hub displacement, front right,"),
        initial!("y_hub_rl_0", "m", 5, "Hub displacement, rear left,"),
        initial!("y_hub_rr_0", "m", 6, "Hub displacement, rear right,"),
        initial!("heave_rate_0", "m/s", 7, "Rate of the heave"),
        initial!("pitch_rate_0", "rad/s", 8, "Rate of the pitch"),
        initial!("roll_rate_0", "rad/s", 9, "Rate of the roll"),
        initial!("v_hub_fl_0", "m/s", 10, "Hub velocity, front left,"),
        initial!("v_hub_fr_0", "m/s", 11, "Hub velocity, front right,"),
        initial!("v_hub_rl_0", "m/s", 12, "Hub velocity, rear left,"),
        initial!("v_hub_rr_0", "m/s", 13, "Hub velocity, rear right,"),
    ]
};

/// The parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Settings {
    car: FullCar,
    speed: f64,
    road: i32,
    road_class: i32,
    seed: i32,
    tracks: i32,
    coherence_decay: f64,
    road_sides: i32,
    bump_height: f64,
    bump_length: f64,
    bump_position: f64,
    sine_amplitude: f64,
    sine_wavelength: f64,
    iso_n_min: f64,
    iso_n_max: f64,
    iso_count: i32,
    /// The state `[q, q']` at the start time (the `*_0` parameters).
    initial: [f64; 2 * DOF],
}

impl Settings {
    /// The start values: a mid-size saloon (`Body::TYPICAL`, typical wheels)
    /// on 20 kN/m springs and 1.5 kN s/m dampers (a body corner of ~300 kg
    /// at 1.3 Hz, damping ratio ~0.3), at 72 km/h over a 5-cm bump under the
    /// left wheels only, so that heave, pitch and roll all move.
    const DEFAULT: Self = Self {
        car: FullCar {
            body: Body::TYPICAL,
            wheel_front: Wheel::TYPICAL,
            wheel_rear: Wheel::TYPICAL,
            strut_front: Strut {
                k: 20_000.0,
                c: 1500.0,
                b: 0.0,
            },
            strut_rear: Strut {
                k: 20_000.0,
                c: 1500.0,
                b: 0.0,
            },
        },
        speed: 20.0,
        road: ROAD_BUMP,
        road_class: 2,
        seed: 1,
        tracks: 1,
        coherence_decay: 2.0,
        road_sides: 1,
        bump_height: 0.05,
        bump_length: 2.0,
        bump_position: 5.0,
        sine_amplitude: 0.01,
        sine_wavelength: 10.0,
        iso_n_min: 0.011,
        iso_n_max: 2.83,
        iso_count: 500,
        initial: [0.0; 2 * DOF],
    };

    fn sides(&self) -> Sides {
        match self.road_sides {
            1 => Sides::Left,
            2 => Sides::Right,
            _ => Sides::Both,
        }
    }

    /// The four wheels' roads `[fl, fr, rl, rr]`.
    pub fn roads(&self) -> [Road; 4] {
        let (left, right) = match self.road {
            ROAD_BUMP => full_car::on_sides(
                Road::bump(self.bump_height, self.bump_length, self.bump_position, self.speed),
                self.sides(),
            ),
            ROAD_SINE => full_car::on_sides(
                Road::sine(self.sine_amplitude, self.sine_wavelength, self.speed),
                self.sides(),
            ),
            ROAD_ISO8608 => {
                let left = Road::iso8608(
                    self.road_class as u32,
                    self.speed,
                    self.seed as u64,
                    self.iso_n_min,
                    self.iso_n_max,
                    self.iso_count as usize,
                );
                let tracks = if self.tracks == 1 {
                    Tracks::Coherent {
                        decay: self.coherence_decay,
                        track: self.car.body.track_front,
                    }
                } else {
                    Tracks::Independent
                };
                let right = full_car::right_track(&left, tracks, self.speed, self.seed as u64);
                (left, right)
            }
            _ => (Road::flat(), Road::flat()),
        };
        full_car::wheel_roads(&left, &right, self.car.body.wheelbase(), self.speed)
    }
}

/// The road and the accelerations at the model's time, shared by a batch of getters.
struct Snapshot {
    roads: [(f64, f64); 4],
    acceleration: [f64; DOF],
}

/// The FullCarRide FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FullCarRide {
    settings: Settings,
    force: [f64; 4],
    force_rate: [f64; 4],
    /// `[q, q']`.
    x: [f64; 2 * DOF],
    time: f64,
    start_time: f64,
    /// The step whose exponential the system keeps
    /// ([`MultiInputSystem::kept_step`]), saved with an FMU state so that a
    /// restored state goes on bit for bit, in any instance.
    kept_step: Option<f64>,
    /// Built from the parameters when first needed; why not, if they make
    /// no solvable system (each valid alone, they can still combine so).
    #[serde(skip)]
    system: OnceCell<Result<MultiInputSystem, String>>,
}

impl FullCarRide {
    fn built(&self) -> Result<&MultiInputSystem, &str> {
        self.system
            .get_or_init(|| {
                MultiInputSystem::try_new(&self.settings.car.system(self.settings.roads())).map(|mut system| {
                    system.keep_step(self.kept_step);
                    system
                })
            })
            .as_ref()
            .map_err(String::as_str)
    }

    /// The system, where the parameters were checked to make one (at the
    /// end of initialization and on a restored state).
    fn system(&self) -> &MultiInputSystem {
        self.built()
            .expect("checked at fmi2ExitInitializationMode and on restore")
    }

    fn parameters_changed(&mut self) {
        self.system = OnceCell::new();
        self.start(self.start_time);
    }

    fn snapshot(&self) -> Snapshot {
        let Ok(system) = self.built() else {
            // In Initialization Mode, before the check: the outputs are NaN,
            // which the framework refuses to return, naming them.
            return Snapshot {
                roads: [(f64::NAN, f64::NAN); 4],
                acceleration: [f64::NAN; DOF],
            };
        };
        let roads = std::array::from_fn(|i| system.road(i).at(self.time));
        let mut acceleration = [0.0; DOF];
        system.acceleration_into(&self.x, self.time, &self.force, &mut acceleration);
        Snapshot { roads, acceleration }
    }

    /// The coordinates differentiated `order` times (0 to 3).
    fn coordinates(&self, order: u8, snap: &Snapshot) -> [f64; DOF] {
        let mut out = [0.0; DOF];
        match order {
            0 => out.copy_from_slice(&self.x[..DOF]),
            1 => out.copy_from_slice(&self.x[DOF..]),
            2 => out = snap.acceleration,
            _ => self.system().jerk_into(
                &self.x[DOF..],
                &snap.acceleration,
                self.time,
                &self.force_rate,
                &mut out,
            ),
        }
        out
    }

    fn corner_of(&self, i: usize, q: &[f64; DOF]) -> f64 {
        let e = self.settings.car.body.corner(i);
        e[0] * q[0] + e[1] * q[1] + e[2] * q[2]
    }

    /// The value of an output, from a snapshot; `order` more time derivatives.
    fn output_from(&self, tag: Tag, extra: u8, snap: &Snapshot) -> f64 {
        let car = &self.settings.car;
        match tag {
            Coordinate(k, o) => self.coordinates(o + extra, snap)[k],
            Corner(i, o) => self.corner_of(i, &self.coordinates(o + extra, snap)),
            Stroke(i, o) => {
                let q = self.coordinates(o + extra, snap);
                self.corner_of(i, &q) - q[3 + i]
            }
            RoadHeight(i) => match extra {
                0 => snap.roads[i].0,
                _ => snap.roads[i].1,
            },
            Tyre(i) => {
                let w = car.wheel(i);
                let (r, rd) = snap.roads[i];
                match extra {
                    0 => w.k_t * (r - self.x[3 + i]) + w.c_t * (rd - self.x[DOF + 3 + i]),
                    _ => {
                        let rdd = self.system().road(i).acceleration(self.time);
                        w.k_t * (rd - self.x[DOF + 3 + i]) + w.c_t * (rdd - snap.acceleration[3 + i])
                    }
                }
            }
            Distance => match extra {
                0 => self.settings.speed * (self.time - self.start_time),
                _ => self.settings.speed,
            },
            Force(i) => self.force[i],
            Other | Initial(_) => 0.0,
        }
    }

    fn output(&self, tag: Tag) -> f64 {
        self.output_from(tag, 0, &self.snapshot())
    }

    fn check_input_derivative(&self, _var: &Row<Self>, _order: usize, _value: f64) -> Result<(), String> {
        Ok(())
    }

    fn set_input_derivative(&mut self, var: &Row<Self>, _order: usize, value: f64) {
        if let Force(i) = var.tag {
            self.force_rate[i] = value;
        }
    }

    fn output_derivative(&self, var: &Row<Self>, _order: usize) -> f64 {
        self.output_from(var.tag, 1, &self.snapshot())
    }

    /// The linear part of an output in a change `dx` of the state and `dacc`
    /// of the accelerations (every output is affine in them at a fixed time).
    fn tangent(&self, tag: Tag, dx: &[f64; 2 * DOF], dacc: &[f64; DOF]) -> f64 {
        let pick = |o: u8| -> [f64; DOF] {
            let mut q = [0.0; DOF];
            match o {
                0 => q.copy_from_slice(&dx[..DOF]),
                1 => q.copy_from_slice(&dx[DOF..]),
                _ => q = *dacc,
            }
            q
        };
        match tag {
            Coordinate(k, o) => pick(o)[k],
            Corner(i, o) => self.corner_of(i, &pick(o)),
            Stroke(i, o) => {
                let q = pick(o);
                self.corner_of(i, &q) - q[3 + i]
            }
            Tyre(i) => {
                let w = self.settings.car.wheel(i);
                -w.k_t * dx[3 + i] - w.c_t * dx[DOF + 3 + i]
            }
            Force(_) | RoadHeight(_) | Distance | Other | Initial(_) => 0.0,
        }
    }

    fn directional_derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) {
        // Exact for the inputs and states: the outputs are affine in them, the
        // accelerations M^-1 (B_f F - C q' - K q + road); parameters by central
        // differences of a rebuilt model (relative step 1e-6), as QuarterCarRoad.
        let table = Self::variables();
        let (mut dx, mut df) = ([0.0; 2 * DOF], [0.0; 4]);
        let mut parameters = false;
        for (&known, &s) in knowns.iter().zip(seed) {
            match table[known as usize].tag {
                Force(i) => df[i] += s,
                Coordinate(k, o @ (0 | 1)) => dx[k + DOF * o as usize] += s,
                // Before the first step the state is the start value; after
                // it a start value no longer acts (fixed: it cannot be set).
                Initial(k) => {
                    if self.time == self.start_time {
                        dx[k] += s;
                    }
                }
                _ => parameters = true,
            }
        }
        let Ok(system) = self.built() else {
            out.fill(f64::NAN);
            return;
        };
        let mut dacc = [0.0; DOF];
        system.acceleration_response_into(&dx, &df, &mut dacc);
        for (&unknown, value) in unknowns.iter().zip(out.iter_mut()) {
            let unknown = &table[unknown as usize];
            *value = self.tangent(unknown.tag, &dx, &dacc);
            if parameters {
                for (&known, &s) in knowns.iter().zip(seed) {
                    let known = &table[known as usize];
                    if known.tag == Other {
                        *value += s * self.parameter_partial(unknown, known);
                    }
                }
            }
        }
    }

    fn parameter_partial(&self, unknown: &Row<Self>, known: &Row<Self>) -> f64 {
        let fmu_framework::Access::Real { set: Some(set), .. } = known.access else {
            return 0.0;
        };
        let x = known.value(self);
        let h = 1e-6 * x.abs().max(1e-3);
        let shifted = |dx: f64| {
            let mut m = self.clone();
            set(&mut m, x + dx);
            m.time = self.time;
            m.x = self.x;
            unknown.value(&m)
        };
        (shifted(h) - shifted(-h)) / (2.0 * h)
    }
}

impl Model for FullCarRide {
    type Tag = Tag;

    const INFO: ModelInfo = ModelInfo {
        model_name: "FullCarRide",
        model_identifier: "FullCarRide",
        description: "7-DOF ride model of a car (body heave, pitch, roll; four wheels on tyres) on a two-track road (flat, bump, sine or ISO 8608), driven by four strut forces; integrated exactly",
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
            force: [0.0; 4],
            force_rate: [0.0; 4],
            x: [0.0; 2 * DOF],
            time: 0.0,
            start_time: 0.0,
            kept_step: None,
            system: OnceCell::new(),
        }
    }

    fn get_reals(&self, vrs: &[u32], out: &mut [f64]) {
        let table = Self::variables();
        let snap = self.snapshot();
        for (&vr, value) in vrs.iter().zip(out) {
            let row = &table[vr as usize];
            *value = match row.tag {
                Other | Force(_) | Initial(_) => row.value(self),
                tag => self.output_from(tag, 0, &snap),
            };
        }
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let (n_min, n_max) = (self.settings.iso_n_min, self.settings.iso_n_max);
        if self.settings.road == ROAD_ISO8608 && n_min >= n_max {
            return Err(format!("iso_n_min = {n_min} must be below iso_n_max = {n_max}"));
        }
        self.built().map(|_| ()).map_err(|why| {
            format!(
                "the body's and wheels' masses and inertias, the struts' inertances, stiffnesses and dampings: {why}"
            )
        })
    }

    fn start(&mut self, start_time: f64) {
        self.start_time = start_time;
        self.time = start_time;
        self.x = self.settings.initial;
        // A run from the start is stepped as in a new instance.
        self.kept_step = None;
        if let Some(Ok(system)) = self.system.get_mut() {
            system.keep_step(None);
        }
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn do_step(&mut self, time: f64, step: f64) -> Step {
        let forces: [LinearForce; 4] = std::array::from_fn(|i| LinearForce {
            f0: self.force[i],
            f1: self.force_rate[i],
            t0: time,
        });
        let mut x = self.x;
        self.system();
        let system = self.system.get_mut().and_then(|s| s.as_mut().ok());
        let system = system.expect("built above");
        system.step_slice(&mut x, time, step, &forces);
        self.kept_step = system.kept_step();
        self.x = x;
        for i in 0..4 {
            self.force[i] += self.force_rate[i] * step;
            self.force_rate[i] = 0.0;
        }
        self.time = time + step;
        Step::Ok
    }

    fn check_state(&self) -> Result<(), String> {
        let finite = self
            .x
            .iter()
            .chain(&self.force)
            .chain(&self.force_rate)
            .chain(&self.settings.initial)
            .chain([&self.time, &self.start_time])
            .all(|x| x.is_finite());
        if !finite || self.time < self.start_time {
            return Err("the state holds a non-finite number or a time before its start".into());
        }
        if !self.kept_step.is_none_or(|h| h.is_finite() && h > 0.0) {
            return Err("the state's kept step is not a finite step size".into());
        }
        if self.settings.road == ROAD_ISO8608 && self.settings.iso_n_min >= self.settings.iso_n_max {
            return Err("the state's ISO 8608 band is empty".into());
        }
        Ok(())
    }

    fn check_restored(&self) -> Result<(), String> {
        self.check_state()?;
        self.built()
            .map(|_| ())
            .map_err(|why| format!("the state's parameters: {why}"))
    }

    fn derivatives_refused(&self) -> Option<&'static str> {
        self.built()
            .is_err()
            .then_some("the parameters make no solvable system (fmi2ExitInitializationMode says why)")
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
    // The bump's edges (front and rear axle) are time events.
    const MODEL_EXCHANGE: Option<ModelExchange<Self>> = Some(ModelExchange::new(
        |q, t| q.time = t,
        |q| q.system().next_edge(q.time, f64::INFINITY),
    ));
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION: &str = r#"
<h2>Model</h2>
<p>A rigid body (mass <code>m_s</code>, inertias <code>I_pitch</code>, <code>I_roll</code> about its
centre of gravity, <code>a</code> and <code>b</code> to the front and rear axles, tracks
<code>track_front</code>, <code>track_rear</code>) in heave, pitch (nose up) and roll (left side up),
on four struts, and four unsprung masses on their tyres (<code>k_t</code>, <code>c_t</code>), each on
its own road; small angles, motion from static equilibrium. The body corner above wheel
<i>i</i> moves by <code>x_i = heave + l_i pitch + w_i roll</code> (<code>l = a</code> front,
<code>-b</code> rear; <code>w = +track/2</code> left, <code>-track/2</code> right). Each strut holds a
passive spring and damper (<code>k_s_*</code>, <code>c_s_*</code>, per axle; set them to 0 when the
harvester brings its own) and the port force <code>F_strut_*</code>, which acts up on the hub and
down on the body corner.</p>
<h3>Ports (per corner fl, fr, rl, rr)</h3>
<p>In: <code>F_strut_*</code> (connect the harvester's strut force). Out: the hub motion
<code>y_hub_*</code>, <code>v_hub_*</code>, <code>a_hub_*</code>, the body corner motion
<code>x_body_*</code>, <code>v_body_*</code>, <code>a_body_*</code>, the stroke
<code>stroke_*</code>, <code>v_stroke_*</code> (corner minus hub), the road and the tyre force.</p>
<h3>Roads</h3>
<ul>
<li>0: flat. 1: a <code>1 - cos</code> bump, 2: a sine, as in QuarterCarRoad, on both tracks or one
(<code>road_sides</code>).</li>
<li>3: ISO 8608 class A-H on two tracks. The left track is QuarterCarRoad's road (<code>iso_count</code>
cosines from <code>seed</code>). The right one has the same cosines (the same PSD, realised exactly)
with each phase shifted by a random angle uniform over <code>[-D, D]</code>, <code>sinc(D) = rho(n)</code>:
the coherency of the tracks is <code>rho(n) = exp(-coherence_decay n track_front)</code> with
<code>tracks = 1</code> (0 gives identical tracks), or 0 with <code>tracks = 0</code> (independent).</li>
<li>The rear wheels see the front wheels' road <code>(a + b) / speed</code> later.</li>
</ul>
<h3>Start</h3>
<p>The coordinates are measured from static equilibrium under gravity (the static loads are in
neither the states nor the forces), so the default start, every state 0, is the car at rest in
equilibrium on a level road. Any other start is given by the fixed parameters <code>heave_0</code>,
<code>pitch_0</code>, <code>roll_0</code>, <code>y_hub_*_0</code> and their rates
<code>heave_rate_0</code>, <code>pitch_rate_0</code>, <code>roll_rate_0</code>, <code>v_hub_*_0</code>:
the state at the start time (<code>fmi2SetupExperiment</code>'s), in Co-Simulation and Model
Exchange alike (<code>fmi2GetContinuousStates</code> returns it after initialization). The states
themselves are outputs with <code>initial="calculated"</code>, which an importer cannot set; their
start follows from these parameters.</p>
<h3>Integration</h3>
<p>Exact, as QuarterCarRoad: the response is the sum of each road cosine's particular solution and a
homogeneous part carried by the matrix exponential of the system augmented with the four strut
forces (linear over a step when their derivatives are given, else held) and any resonant cosine;
the bump edges are breakpoints. The body needs no spring (<code>k_s_* = 0</code>): no inverse of the
stiffness is used. In Model Exchange the states are the seven coordinates and their rates, and the
bump edges are time events.</p>
"#;
