//! FullCarRide through the framework's safe instance API: exactness, the
//! symmetries of the car, the rear-axle delay, derivatives, against closed
//! forms and an independent frequency-domain solution.

use fmu_framework::Model;
use fmu_framework::instance::{Call, Instance, Interface};
use full_car_ride::{FullCarRide, ROAD_BUMP, ROAD_FLAT, ROAD_SINE};
use std::f64::consts::PI;

fn vr(name: &str) -> u32 {
    FullCarRide::variables()
        .iter()
        .position(|v| v.name == name)
        .expect(name) as u32
}

/// Initialized with Integer parameters `integers` and Real parameters or inputs `reals`.
fn ready(integers: &[(&str, i32)], reals: &[(&str, f64)]) -> Instance<FullCarRide> {
    let guid = fmu_framework::xml::guid::<FullCarRide>().unwrap();
    let mut fmu = Instance::<FullCarRide>::new(
        "car",
        guid,
        Interface::CoSimulation,
        Box::new(|_, _, m| panic!("{m}")),
        false,
    );
    for (name, value) in integers {
        fmu.set_integer(&[vr(name)], &[*value]).unwrap();
    }
    for (name, value) in reals {
        fmu.set_real(&[vr(name)], &[*value]).unwrap();
    }
    fmu.run(Call::EnterInitializationMode, |f| f.enter_initialization_mode())
        .unwrap();
    fmu.run(Call::ExitInitializationMode, |f| f.exit_initialization_mode())
        .unwrap();
    fmu
}

fn get(fmu: &mut Instance<FullCarRide>, name: &str) -> f64 {
    let mut x = [0.0];
    fmu.get_real(&[vr(name)], &mut x).unwrap();
    x[0]
}

const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];

#[test]
fn equal_forces_on_a_flat_road_settle_on_the_static_deflection() {
    // F up on every hub and down on every corner: in equilibrium the tyres
    // carry nothing (k_t y = F + k_s s = 0) and the springs all of it,
    // s = -F / k_s, the body level: heave = -F / k_s, pitch = roll = 0 (the
    // same spring at every corner). Damped at ~0.3 of critical, after 20 s
    // the transient is below e^-40 of it.
    let force = 800.0;
    let reals: Vec<(String, f64)> = CORNERS.iter().map(|c| (format!("F_strut_{c}"), force)).collect();
    let reals: Vec<(&str, f64)> = reals.iter().map(|(n, x)| (n.as_str(), *x)).collect();
    let mut fmu = ready(&[("road", ROAD_FLAT)], &reals);
    fmu.do_step(0.0, 20.0).unwrap();
    let k_s = get(&mut fmu, "k_s_front");
    assert!((get(&mut fmu, "heave") + force / k_s).abs() < 1e-12);
    for name in ["pitch", "roll", "y_hub_fl", "y_hub_rr", "a_heave"] {
        let name = if name == "a_heave" { "heave_acc" } else { name };
        assert!(get(&mut fmu, name).abs() < 1e-12, "{name}");
    }
    assert!((get(&mut fmu, "stroke_rl") + force / k_s).abs() < 1e-12);
}

#[test]
fn one_long_step_equals_many_short_ones_across_the_bump_edges() {
    // Exact integration: the state does not depend on the communication
    // step, bump edges (front and rear, 0.25 s to 0.485 s) inside or not.
    let run = |steps: usize| {
        let mut fmu = ready(&[("road", ROAD_BUMP), ("road_sides", 1)], &[]);
        let h = 0.8 / steps as f64;
        for i in 0..steps {
            fmu.do_step(i as f64 * h, h).unwrap();
        }
        [
            "heave",
            "pitch",
            "roll",
            "y_hub_fl",
            "y_hub_rl",
            "v_hub_rl",
            "roll_rate",
        ]
        .map(|n| get(&mut fmu, n))
    };
    let (one, many) = (run(1), run(800));
    for (a, b) in one.iter().zip(&many) {
        // Rounding: 800 steps against one exponential squared 2^~12 times.
        assert!((a - b).abs() < 1e-11 * (1.0 + b.abs()), "{one:?} vs {many:?}");
    }
    assert!(many[2].abs() > 1e-4, "a one-sided bump rolls the body: {many:?}");
}

#[test]
fn a_bump_on_both_tracks_neither_rolls_nor_moves_left_from_right() {
    let mut fmu = ready(&[("road", ROAD_BUMP), ("road_sides", 0)], &[]);
    let mut max_pitch: f64 = 0.0;
    for i in 0..1000 {
        fmu.do_step(i as f64 * 1e-3, 1e-3).unwrap();
        // Not bit for bit: the exponential mixes the coordinates, so the
        // symmetric motion leaks at rounding level (1e-16 of 5 cm).
        assert!(get(&mut fmu, "roll").abs() < 1e-15);
        assert!((get(&mut fmu, "y_hub_fl") - get(&mut fmu, "y_hub_fr")).abs() < 1e-15);
        assert!((get(&mut fmu, "x_body_rl") - get(&mut fmu, "x_body_rr")).abs() < 1e-15);
        max_pitch = max_pitch.max(get(&mut fmu, "pitch").abs());
    }
    assert!(max_pitch > 1e-4);
}

#[test]
fn the_rear_wheels_meet_the_bump_a_wheelbase_later() {
    // Before the front wheel reaches the bump nothing moves; the rear road
    // at t + L / V is the front road at t.
    let mut fmu = ready(&[("road", ROAD_BUMP)], &[("speed", 10.0)]);
    let (a, b) = (get(&mut fmu, "a"), get(&mut fmu, "b"));
    let delay = (a + b) / 10.0;
    let mut front = Vec::new();
    let mut rear = Vec::new();
    let h = 1e-3;
    for i in 0..2000 {
        fmu.do_step(i as f64 * h, h).unwrap();
        front.push(get(&mut fmu, "r_road_fl"));
        rear.push(get(&mut fmu, "r_road_rl"));
        if (i + 1) as f64 * h < 0.5 {
            assert_eq!(get(&mut fmu, "heave"), 0.0);
        }
    }
    let lag = (delay / h).round() as usize;
    assert_eq!(lag, 270);
    for i in 0..front.len() - lag {
        assert!((front[i] - rear[i + lag]).abs() < 1e-12, "{i}");
    }
    assert!(front.iter().cloned().fold(0.0, f64::max) > 0.049);
}

#[test]
fn sine_response_matches_the_phasor_solution_of_independently_written_equations() {
    // A sine on the left track, steady state after 60 s: the FMU's front
    // left hub and body corner against the phasor solution of the 7-DOF
    // equations written out here by hand, force by force (not from the
    // physics crate's matrices), solved by complex Gaussian elimination.
    let (speed, amp, wavelength) = (10.0, 0.01, 7.0);
    let mut fmu = ready(
        &[("road", ROAD_SINE), ("road_sides", 1)],
        &[
            ("speed", speed),
            ("sine_amplitude", amp),
            ("sine_wavelength", wavelength),
        ],
    );
    let p = |fmu: &mut Instance<FullCarRide>, n: &str| get(fmu, n);
    let (m, ip, ir, a, b, tf, tr) = (
        p(&mut fmu, "m_s"),
        p(&mut fmu, "I_pitch"),
        p(&mut fmu, "I_roll"),
        p(&mut fmu, "a"),
        p(&mut fmu, "b"),
        p(&mut fmu, "track_front"),
        p(&mut fmu, "track_rear"),
    );
    let (mu, kt, ks, cs) = (
        p(&mut fmu, "m_u_front"),
        p(&mut fmu, "k_t"),
        p(&mut fmu, "k_s_front"),
        p(&mut fmu, "c_s_front"),
    );
    let w = 2.0 * PI * speed / wavelength;
    let delay = (a + b) / speed;
    // Complex arithmetic on (re, im) pairs.
    type C = (f64, f64);
    let mul = |x: C, y: C| (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0);
    let div = |x: C, y: C| {
        let d = y.0 * y.0 + y.1 * y.1;
        ((x.0 * y.0 + x.1 * y.1) / d, (x.1 * y.0 - x.0 * y.1) / d)
    };
    // Unknowns [z, theta, phi, y1..y4]; the road at wheel i is amp *
    // e^(i w t) * phase_i (the sine's -pi/2 and the rear delay).
    let lever = [(a, tf / 2.0), (a, -tf / 2.0), (-b, tr / 2.0), (-b, -tr / 2.0)];
    let road: [C; 4] = [
        (0.0, -amp),
        (0.0, 0.0),
        mul((0.0, -amp), ((-w * delay).cos(), (-w * delay).sin())),
        (0.0, 0.0),
    ];
    let strut: C = (ks, w * cs);
    let mut rows = vec![[(0.0, 0.0); 8]; 7];
    // Body: -w^2 M_body q_b = -sum_i strut (x_i - y_i) (1, l_i, t_i).
    for (r, inertia) in [m, ip, ir].into_iter().enumerate() {
        rows[r][r].0 -= w * w * inertia;
    }
    for (i, &(l, t)) in lever.iter().enumerate() {
        let arm = [1.0, l, t];
        for r in 0..3 {
            for c in 0..3 {
                rows[r][c].0 += strut.0 * arm[r] * arm[c];
                rows[r][c].1 += strut.1 * arm[r] * arm[c];
            }
            rows[r][3 + i].0 -= strut.0 * arm[r];
            rows[r][3 + i].1 -= strut.1 * arm[r];
        }
        // Hub: -w^2 m_u y_i = strut (x_i - y_i) - k_t (y_i - r_i).
        let h = 3 + i;
        rows[h][h].0 += -w * w * mu + kt + strut.0;
        rows[h][h].1 += strut.1;
        for c in 0..3 {
            rows[h][c].0 -= strut.0 * arm[c];
            rows[h][c].1 -= strut.1 * arm[c];
        }
        rows[h][7] = (kt * road[i].0, kt * road[i].1);
    }
    for col in 0..7 {
        let pivot = (col..7)
            .max_by(|&x, &y| {
                let n = |r: usize| rows[r][col].0.hypot(rows[r][col].1);
                n(x).total_cmp(&n(y))
            })
            .unwrap();
        rows.swap(col, pivot);
        let pivot_row = rows[col];
        for (r, row) in rows.iter_mut().enumerate() {
            if r != col {
                let f = div(row[col], pivot_row[col]);
                for (x, p) in row.iter_mut().zip(pivot_row) {
                    let s = mul(f, p);
                    x.0 -= s.0;
                    x.1 -= s.1;
                }
            }
        }
    }
    let q: Vec<C> = (0..7).map(|r| div(rows[r][7], rows[r][r])).collect();
    let corner = (
        q[0].0 + a * q[1].0 + tf / 2.0 * q[2].0,
        q[0].1 + a * q[1].1 + tf / 2.0 * q[2].1,
    );
    let at = |z: C, t: f64| z.0 * (w * t).cos() - z.1 * (w * t).sin();
    let h = 2e-3;
    let mut err: f64 = 0.0;
    for i in 0..32_000 {
        fmu.do_step(i as f64 * h, h).unwrap();
        let t = (i + 1) as f64 * h;
        if t > 60.0 {
            err = err
                .max((get(&mut fmu, "y_hub_fl") - at(q[3], t)).abs())
                .max((get(&mut fmu, "x_body_fl") - at(corner, t)).abs())
                .max((get(&mut fmu, "roll") - at(q[2], t)).abs());
        }
    }
    // The slowest mode decays by e^-(zeta w_n t) with zeta w_n ~ 2.5 1/s at
    // least: gone by 60 s; the rest is rounding of a 1e-2 m response.
    assert!(err < 1e-13, "{err:e}");
}

#[test]
fn output_derivatives_are_the_time_derivatives_of_the_outputs() {
    // Against central differences of the exact trajectory over +-10 us
    // (error ~ (w dt)^2 / 6 of the rate, w <= 70 rad/s: 1e-7 relative).
    let reals = [("F_strut_fl", 300.0), ("F_strut_rr", -200.0)];
    let names = [
        "heave",
        "pitch_rate",
        "a_hub_fl",
        "x_body_fr",
        "v_body_rl",
        "stroke_rr",
        "v_stroke_fl",
        "F_tyre_fl",
        "r_road_fl",
    ];
    let dt = 1e-5;
    let at = |t: f64| {
        let mut fmu = ready(&[("road", ROAD_BUMP)], &reals);
        fmu.do_step(0.0, t).unwrap();
        names.map(|n| get(&mut fmu, n))
    };
    let t = 0.3;
    let mut fmu = ready(&[("road", ROAD_BUMP)], &reals);
    fmu.do_step(0.0, t).unwrap();
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut rates = vec![0.0; names.len()];
    fmu.get_real_output_derivatives(&vrs, &vec![1; names.len()], &mut rates)
        .unwrap();
    let (plus, minus) = (at(t + dt), at(t - dt));
    for (k, name) in names.iter().enumerate() {
        let fd = (plus[k] - minus[k]) / (2.0 * dt);
        assert!(
            (fd - rates[k]).abs() < 1e-6 * rates[k].abs().max(1.0),
            "{name}: {fd} vs {}",
            rates[k]
        );
    }
}

/// The 14 start-value parameters, in the order of the state `[q, q']`.
const START_VALUES: [&str; 14] = [
    "heave_0",
    "pitch_0",
    "roll_0",
    "y_hub_fl_0",
    "y_hub_fr_0",
    "y_hub_rl_0",
    "y_hub_rr_0",
    "heave_rate_0",
    "pitch_rate_0",
    "roll_rate_0",
    "v_hub_fl_0",
    "v_hub_fr_0",
    "v_hub_rl_0",
    "v_hub_rr_0",
];

/// The state each start value sets.
fn state_of(start_value: &str) -> &str {
    start_value.strip_suffix("_0").unwrap()
}

#[test]
fn the_start_values_are_the_state_in_initialization_mode_and_model_exchange() {
    // Distinct values per state, so that a start value on the wrong state shows.
    let values: Vec<f64> = (0..14)
        .map(|k| 1e-3 * (k as f64 + 1.0) * if k % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let guid = fmu_framework::xml::guid::<FullCarRide>().unwrap();
    let mut fmu = Instance::<FullCarRide>::new(
        "car",
        guid,
        Interface::ModelExchange,
        Box::new(|_, _, m| panic!("{m}")),
        false,
    );
    fmu.setup_experiment(0.5, None).unwrap();
    fmu.run(Call::EnterInitializationMode, |f| f.enter_initialization_mode())
        .unwrap();
    // Set in Initialization Mode (fixed parameters may be), read back as the states.
    let vrs: Vec<u32> = START_VALUES.iter().map(|n| vr(n)).collect();
    fmu.set_real(&vrs, &values).unwrap();
    for (name, &value) in START_VALUES.iter().zip(&values) {
        assert_eq!(get(&mut fmu, state_of(name)), value, "{name}");
    }
    // The stroke follows: corner minus hub, front left.
    let (a, t) = (get(&mut fmu, "a"), get(&mut fmu, "track_front"));
    let stroke = values[0] + a * values[1] + t / 2.0 * values[2] - values[3];
    assert!((get(&mut fmu, "stroke_fl") - stroke).abs() < 1e-15);
    // The states' derivatives in a start value (Initialization Mode: parameters are knowns).
    let unknowns = [vr("pitch"), vr("heave"), vr("stroke_fl"), vr("v_stroke_rr")];
    let mut d = [f64::NAN; 4];
    fmu.directional_derivative(&unknowns, &[vr("pitch_0")], &[1.0], &mut d)
        .unwrap();
    assert_eq!(d[..3], [1.0, 0.0, a]);
    assert_eq!(d[3], 0.0);
    fmu.run(Call::ExitInitializationMode, |f| f.exit_initialization_mode())
        .unwrap();
    let mut x = vec![0.0; fmu.number_of_states()];
    fmu.get_continuous_states(&mut x).unwrap();
    // The continuous states in the description's order (coordinates, then rates).
    let mut states: Vec<(u32, f64)> = START_VALUES
        .iter()
        .zip(&values)
        .map(|(n, &v)| (vr(state_of(n)), v))
        .collect();
    states.sort_by_key(|&(vr, _)| vr);
    assert_eq!(x, states.iter().map(|&(_, v)| v).collect::<Vec<_>>());
    // fmi2Reset: back at rest.
    fmu.reset().unwrap();
    assert_eq!(get(&mut fmu, "pitch"), 0.0);
}

#[test]
fn a_run_started_from_the_state_of_another_continues_it() {
    // Over the one-sided bump (heave, pitch, roll and all four hubs move):
    // stop at 0.31 s, start a second instance at 0.31 s with that state as its
    // start values, and step both to 1 s. The roads are functions of absolute
    // time, so the two runs are the same exact steps from the same state.
    let mut first = ready(&[], &[]);
    first.do_step(0.0, 0.31).unwrap();
    let state: Vec<f64> = START_VALUES.iter().map(|n| get(&mut first, state_of(n))).collect();
    assert!(state.iter().all(|x| x.abs() > 1e-6), "{state:?}");
    let guid = fmu_framework::xml::guid::<FullCarRide>().unwrap();
    let mut second = Instance::<FullCarRide>::new(
        "car",
        guid,
        Interface::CoSimulation,
        Box::new(|_, _, m| panic!("{m}")),
        false,
    );
    second.setup_experiment(0.31, None).unwrap();
    let vrs: Vec<u32> = START_VALUES.iter().map(|n| vr(n)).collect();
    second.set_real(&vrs, &state).unwrap();
    second
        .run(Call::EnterInitializationMode, |f| f.enter_initialization_mode())
        .unwrap();
    second
        .run(Call::ExitInitializationMode, |f| f.exit_initialization_mode())
        .unwrap();
    for i in 0..69 {
        let t = 0.31 + i as f64 * 0.01;
        first.do_step(t, 0.01).unwrap();
        second.do_step(t, 0.01).unwrap();
        for name in START_VALUES.map(state_of).iter().chain(&["stroke_rl", "a_body_fr"]) {
            let (x, y) = (get(&mut first, name), get(&mut second, name));
            // The same operations on the same numbers: equal but for the
            // rounding of the start time's sum (1e-12 of a 1e-2 response).
            assert!((x - y).abs() <= 1e-12 * x.abs().max(1e-2), "{name} at {t}: {x} vs {y}");
        }
    }
}

/// Parameters each valid alone can still make no solvable system: a body of
/// 1e-310 kg (subnormal) has no finite inverse mass. Initialization must
/// refuse them, naming them; the outputs read before that are refused, not
/// NaN.
#[test]
fn parameters_that_make_no_solvable_system_are_refused_at_the_end_of_initialization() {
    let log = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
    let sink = log.clone();
    let guid = fmu_framework::xml::guid::<FullCarRide>().unwrap();
    let mut fmu = Instance::<FullCarRide>::new(
        "car",
        guid,
        Interface::CoSimulation,
        Box::new(move |_, _, m| sink.lock().unwrap().push(m.to_owned())),
        false,
    );
    fmu.set_real(&[vr("m_s")], &[1e-310]).unwrap();
    fmu.run(Call::EnterInitializationMode, |f| f.enter_initialization_mode())
        .unwrap();
    let mut heave = [0.0];
    let read = fmu.get_real(&[vr("a_body_fl")], &mut heave);
    assert!(read.is_err(), "a non-finite output was returned: {heave:?}");
    fmu.run(Call::ExitInitializationMode, |f| f.exit_initialization_mode())
        .expect_err("a body of 1e-310 kg was accepted");
    let message = log.lock().unwrap().last().cloned().unwrap_or_default();
    assert!(
        message.contains("masses") && message.contains("not invertible"),
        "{message}"
    );
}
