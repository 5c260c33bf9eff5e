//! The monolithic full car with four linear BS-EHSA harvesters as its
//! struts, solved exactly (the reference for the full car's co-simulation),
//! written as CSV.
//!
//! `cargo run --release --example full_car_reference -- [key=value ...]`
//! with keys k (harvester spring), r_load, m_s, i_pitch, i_roll, a, b,
//! track_front, track_rear, m_u, k_t, c_t, speed, road (bump|sine|iso|flat),
//! sides (both|left|right, bump and sine), tracks (independent|coherent, iso),
//! decay, bump_height, bump_length, bump_position, sine_amplitude,
//! sine_wavelength, class, seed, n_min, n_max, count, t_end, dt (output
//! interval), out (file; standard output if absent). Defaults are those of
//! FullCarRide with its passive struts replaced by harvesters of Table 1 on a
//! 20 kN/m spring at 10 Ohm. Each strut is the harvester's linear element
//! between body corner and hub: spring k, damping c_eq(R_load), inertance
//! m_eq - m (model notes, Sect. 10). Columns: time, heave, pitch, roll,
//! their accelerations (heave_acc, pitch_acc, roll_acc), then per corner
//! y_hub, x_body, stroke, v_stroke, a_body, F_strut, P_load (suffixed _fl,
//! _fr, _rl, _rr). With `power=1` it prints instead the steady-state mean
//! load power per corner (frequency domain) and the Zuo-Zhang closed form of
//! one wheel.

use ballscrew_ehsa::physics::Params;
use ballscrew_ehsa::physics::full_car::{self, Body, DOF, FullCar, Sides, Strut, Tracks};
use ballscrew_ehsa::physics::multi_input::{LinearForce, MultiInputSystem};
use ballscrew_ehsa::physics::quarter_car::{Wheel, zuo_zhang_power};
use ballscrew_ehsa::physics::road::{Road, iso8608_gd_n0};
use std::collections::HashMap;
use std::io::Write;

fn main() {
    let args: HashMap<String, String> = std::env::args()
        .skip(1)
        .filter_map(|a| a.split_once('=').map(|(k, v)| (k.to_owned(), v.to_owned())))
        .collect();
    let num = |key: &str, default: f64| -> f64 {
        args.get(key).map_or(default, |v| {
            v.parse().unwrap_or_else(|_| panic!("{key}={v} is not a number"))
        })
    };
    let word = |key: &str, default: &'static str| args.get(key).map_or(default, String::as_str).to_owned();
    let p = Params {
        k: num("k", 20_000.0),
        amplitude: 0.0,
        ..Params::PAPER
    };
    let r_load = num("r_load", 10.0);
    let strut = Strut {
        k: p.k,
        c: p.damping(r_load),
        b: p.equivalent_mass() - p.m,
    };
    let wheel = Wheel {
        m_u: num("m_u", Wheel::TYPICAL.m_u),
        k_t: num("k_t", Wheel::TYPICAL.k_t),
        c_t: num("c_t", Wheel::TYPICAL.c_t),
    };
    let t = Body::TYPICAL;
    let car = FullCar {
        body: Body {
            mass: num("m_s", t.mass),
            pitch_inertia: num("i_pitch", t.pitch_inertia),
            roll_inertia: num("i_roll", t.roll_inertia),
            a: num("a", t.a),
            b: num("b", t.b),
            track_front: num("track_front", t.track_front),
            track_rear: num("track_rear", t.track_rear),
        },
        wheel_front: wheel,
        wheel_rear: wheel,
        strut_front: strut,
        strut_rear: strut,
    };
    let speed = num("speed", 20.0);
    let class = num("class", 2.0) as u32;
    let sides = match word("sides", "left").as_str() {
        "both" => Sides::Both,
        "left" => Sides::Left,
        "right" => Sides::Right,
        other => panic!("unknown sides {other}"),
    };
    let (left, right) = match word("road", "bump").as_str() {
        "bump" => full_car::on_sides(
            Road::bump(
                num("bump_height", 0.05),
                num("bump_length", 2.0),
                num("bump_position", 5.0),
                speed,
            ),
            sides,
        ),
        "sine" => full_car::on_sides(
            Road::sine(num("sine_amplitude", 0.01), num("sine_wavelength", 10.0), speed),
            sides,
        ),
        "iso" => {
            let seed = num("seed", 1.0) as u64;
            let left = Road::iso8608(
                class,
                speed,
                seed,
                num("n_min", 0.011),
                num("n_max", 2.83),
                num("count", 500.0) as usize,
            );
            let tracks = match word("tracks", "coherent").as_str() {
                "independent" => Tracks::Independent,
                "coherent" => Tracks::Coherent {
                    decay: num("decay", 2.0),
                    track: car.body.track_front,
                },
                other => panic!("unknown tracks {other}"),
            };
            let right = full_car::right_track(&left, tracks, speed, seed);
            (left, right)
        }
        "flat" => (Road::flat(), Road::flat()),
        other => panic!("unknown road {other}"),
    };
    let roads = full_car::wheel_roads(&left, &right, car.body.wheelbase(), speed);
    let share = r_load / (p.r_int + r_load);
    if num("power", 0.0) != 0.0 {
        println!("corner,load_power_W,zuo_zhang_load_power_W");
        let zuo_zhang = zuo_zhang_power(wheel.k_t, iso8608_gd_n0(class), speed) * share;
        for (i, name) in full_car::CORNERS.iter().enumerate() {
            println!("{name},{},{zuo_zhang}", car.steady_strut_power(&roads, i) * share);
        }
        return;
    }
    let mut system = MultiInputSystem::new(&car.system(roads));
    let (t_end, dt) = (num("t_end", 2.0), num("dt", 1e-3));
    let mut out: Box<dyn Write> = match args.get("out") {
        Some(path) => Box::new(std::fs::File::create(path).expect("output file")),
        None => Box::new(std::io::stdout()),
    };
    let mut header = vec!["time".to_owned(), "heave".into(), "pitch".into(), "roll".into()];
    header.extend(["heave_acc".into(), "pitch_acc".into(), "roll_acc".into()]);
    for c in full_car::CORNERS {
        for q in ["y_hub", "x_body", "stroke", "v_stroke", "a_body", "F_strut", "P_load"] {
            header.push(format!("{q}_{c}"));
        }
    }
    writeln!(out, "{}", header.join(",")).unwrap();
    let g_load = p.load_power_gain(r_load);
    let mut x = [0.0; 2 * DOF];
    let zero = [LinearForce::default(); 4];
    let steps = (t_end / dt).round() as usize;
    for i in 0..=steps {
        let t = i as f64 * dt;
        if i > 0 {
            let t0 = (i - 1) as f64 * dt;
            system.step_slice(&mut x, t0, t - t0, &zero);
        }
        let mut acc = [0.0; DOF];
        system.acceleration_into(&x, t, &[0.0; 4], &mut acc);
        let mut row = vec![t, x[0], x[1], x[2], acc[0], acc[1], acc[2]];
        for i in 0..4 {
            let d = car.stroke(i);
            let e = car.body.corner(i);
            let dot = |q: &[f64]| (0..DOF).map(|k| d[k] * q[k]).sum::<f64>();
            let (s, sd, sdd) = (dot(&x[..DOF]), dot(&x[DOF..]), dot(&acc));
            let corner = |q: &[f64]| e[0] * q[0] + e[1] * q[1] + e[2] * q[2];
            // The hub force of the strut (the harvester's F_base).
            let force = strut.k * s + strut.c * sd + strut.b * sdd;
            row.extend([x[3 + i], corner(&x), s, sd, corner(&acc), force, g_load * sd * sd]);
        }
        let line: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        writeln!(out, "{}", line.join(",")).unwrap();
    }
}
