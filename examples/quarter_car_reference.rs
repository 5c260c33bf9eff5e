//! The monolithic quarter car with the BS-EHSA as its suspension, solved
//! exactly (the reference for co-simulation), written as CSV.
//!
//! `cargo run --release --example quarter_car_reference -- [key=value ...]`
//! with keys m, k, r_load, m_u, k_t, c_t, speed, road (bump|sine|iso|flat),
//! bump_height, bump_length, bump_position, sine_amplitude, sine_wavelength,
//! class, seed, n_min, n_max, count, t_end, dt (output interval), out (file;
//! standard output if absent). Defaults are those of the two FMUs, except the
//! harvester's A = 0. With `power=1` it prints instead the steady-state mean
//! damper and load power of the road's cosines (frequency domain) and the
//! Zuo-Zhang closed form.

use ballscrew_ehsa::physics::harmonic::{HarmonicSystem, LinearForce};
use ballscrew_ehsa::physics::quarter_car::{Wheel, quarter_car, zuo_zhang_power};
use ballscrew_ehsa::physics::road::{Road, iso8608_gd_n0};
use ballscrew_ehsa::physics::{K_SOFT, Params};
use nalgebra::DVector;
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
    let p = Params {
        m: num("m", 300.0),
        k: num("k", K_SOFT),
        amplitude: 0.0,
        ..Params::PAPER
    };
    let r_load = num("r_load", 490.0);
    let wheel = Wheel {
        m_u: num("m_u", Wheel::TYPICAL.m_u),
        k_t: num("k_t", Wheel::TYPICAL.k_t),
        c_t: num("c_t", Wheel::TYPICAL.c_t),
    };
    let speed = num("speed", 96.0 / 3.6);
    let class = num("class", 2.0) as u32;
    let road = match args.get("road").map_or("bump", String::as_str) {
        "bump" => Road::bump(
            num("bump_height", 0.05),
            num("bump_length", 2.0),
            num("bump_position", 5.0),
            speed,
        ),
        "sine" => Road::sine(num("sine_amplitude", 0.01), num("sine_wavelength", 10.0), speed),
        "iso" => Road::iso8608(
            class,
            speed,
            num("seed", 1.0) as u64,
            num("n_min", 0.011),
            num("n_max", 2.83),
            num("count", 500.0) as usize,
        ),
        "flat" => Road::flat(),
        other => panic!("unknown road {other}"),
    };
    let mut system = HarmonicSystem::new(&quarter_car(&p, r_load, &wheel), road);
    if num("power", 0.0) != 0.0 {
        let damper = system.steady_damper_power(0);
        let share = r_load / (p.r_int + r_load);
        println!("damper_power_W,load_power_W,zuo_zhang_W");
        println!(
            "{damper},{},{}",
            damper * share,
            zuo_zhang_power(wheel.k_t, iso8608_gd_n0(class), speed)
        );
        return;
    }
    let (t_end, dt) = (num("t_end", 2.0), num("dt", 1e-3));
    let mut out: Box<dyn Write> = match args.get("out") {
        Some(path) => Box::new(std::fs::File::create(path).expect("output file")),
        None => Box::new(std::io::stdout()),
    };
    writeln!(out, "time,z,v,y_hub,v_hub,a_hub,a_body,F_base,P_load").unwrap();
    let g_load = p.load_power_gain(r_load);
    let mut x = DVector::from_vec(vec![0.0; 4]);
    let steps = (t_end / dt).round() as usize;
    for i in 0..=steps {
        let t = i as f64 * dt;
        if i > 0 {
            let t0 = (i - 1) as f64 * dt;
            system.step(&mut x, t0, t - t0, LinearForce::default());
        }
        let acc = system.acceleration(&x, t, 0.0);
        let a_body = acc[0] + acc[1];
        writeln!(
            out,
            "{t},{},{},{},{},{},{a_body},{},{}",
            x[0],
            x[2],
            x[1],
            x[3],
            acc[1],
            -p.m * a_body,
            g_load * x[2] * x[2]
        )
        .unwrap();
    }
}
