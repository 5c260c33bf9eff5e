//! The opt-in extensions through the exported C API (issue 12): their
//! parameters refused one by one by the table's rules, together when
//! initialization ends; the outputs and the extended stepper.
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::fmi2::*;
use common::*;
use fmu_conformance::importer::DISCARD;

fn set_integer(fmu: &Fmu, name: &str, value: i32) -> fmu_framework::ffi::fmi2Status {
    unsafe { fmi2SetInteger(fmu.c, &vr(name), 1, &value) }
}

#[test]
fn bad_single_values_are_refused_named_and_not_applied() {
    for (name, value, why) in [
        ("F_c", -1.0, "must be >= 0"),
        ("F_s", -0.5, "must be >= 0"),
        ("c_v", -2.0, "must be >= 0"),
        ("V_bat", -12.0, "must be >= 0"),
        ("stroke_max", -0.05, "must be >= 0"),
        ("k_stop", f64::NAN, "must be finite"),
        ("L_coil", -1e-3, "must be >= 0"),
        ("eta_g_back", 1.2, "must be in (0, 1]"),
        ("eta_g_back", -0.1, "must be in (0, 1]"),
        ("eta_b_back", 0.0, "must be in (0, 1]"),
        ("eta_b_back", 1.01, "must be in (0, 1]"),
    ] {
        let fmu = Fmu::instantiate("bad");
        assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
        let before = fmu.get(name);
        assert_eq!(fmu.set(name, value), ERROR, "{name} = {value}");
        let message = fmu.log.last();
        assert!(
            message.contains(&format!("{name} = {value}")) && message.contains(why),
            "{message}"
        );
        assert_eq!(fmu.get(name).to_bits(), before.to_bits(), "{name} unchanged");
    }
    let fmu = Fmu::instantiate("bad");
    assert_eq!(set_integer(&fmu, "load_type", 3), ERROR);
    assert!(fmu.log.last().contains("load_type = 3"), "{}", fmu.log.last());
    let fmu = Fmu::instantiate("bad");
    assert_eq!(set_integer(&fmu, "efficiency_model", 2), ERROR);
    assert!(fmu.log.last().contains("efficiency_model = 2"), "{}", fmu.log.last());
}

/// Sets `reals` and `integers`, then ends initialization: fmi2Error with a
/// message that contains `says`, every value as it was set, and a Reset
/// that recovers.
fn refused_together(reals: &[(&str, f64)], integers: &[(&str, i32)], says: &[&str]) {
    let fmu = Fmu::instantiate("together");
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    for &(name, value) in reals {
        assert_eq!(fmu.set(name, value), OK, "{name}");
    }
    for &(name, value) in integers {
        assert_eq!(set_integer(&fmu, name, value), OK, "{name}");
    }
    let before = fmu.get_all();
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, ERROR, "{says:?}");
    let message = fmu.log.last();
    assert!(message.starts_with("fmi2ExitInitializationMode: "), "{message}");
    for s in says {
        assert!(message.contains(s), "{message} lacks {s}");
    }
    // Error state: getters answer, nothing moved; stepping is refused.
    let after = fmu.get_all();
    assert_eq!(
        before.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(fmu.step(0.0, 1e-3), ERROR);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        OK,
        "{:?}",
        fmu.log.messages()
    );
}

#[test]
fn bad_combinations_are_refused_when_initialization_ends() {
    refused_together(&[("F_c", 20.0), ("F_s", 10.0)], &[], &["F_s = 10", "F_c = 20"]);
    // F_s = 0 (no sticking) with Coulomb friction is F_s < F_c too.
    refused_together(&[("F_c", 20.0)], &[], &["F_s = 0", "at least F_c"]);
    refused_together(&[("stroke_max", 0.05)], &[], &["k_stop = 0", "stroke_max = 0.05"]);
}

fn get_integer(fmu: &Fmu, name: &str) -> i32 {
    let mut x = i32::MIN;
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &vr(name), 1, &mut x) }, OK);
    x
}

/// `integral -F_base y' dt` by Simpson's rule on the FMU's own outputs at
/// steps of `h` over `n` steps (a multiple of 4), with `R_load` switched to
/// `r_late` halfway, where two of Simpson's panels meet.
fn base_work_by_quadrature(fmu: &Fmu, n: usize, h: f64, r_late: f64) -> f64 {
    let power = |f: &Fmu| -f.get("F_base") * (f.get("v_body") - f.get("v"));
    let mut sum = power(fmu);
    for i in 1..=n {
        assert_eq!(fmu.step((i - 1) as f64 * h, h), OK);
        if i == n / 2 {
            // F_base jumps with the load: each panel takes its own side's value.
            sum += power(fmu);
            assert_eq!(fmu.set("R_load", r_late), OK);
            sum += power(fmu);
            continue;
        }
        let weight = if i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += weight * power(fmu);
    }
    sum * h / 3.0
}

#[test]
fn input_energy_without_extensions_is_the_base_work() {
    // k_t != k_e: the damping's power is (k_t / k_e) (P_load + P_int), not
    // their sum; and a load that changes halfway.
    let k_e = ballscrew_ehsa::physics::Params::PAPER.k_e;
    let fmu = Fmu::ready(&[("k_t", 2.0 * k_e), ("v0", 0.3)]);
    assert_eq!(fmu.get("E_in"), 0.0);
    assert_eq!(get_integer(&fmu, "mode"), 0);
    let (n, h) = (20_000, 1e-4);
    let quadrature = base_work_by_quadrature(&fmu, n, h, 120.0);
    let e_in = fmu.get("E_in");
    // Simpson's error over 2 s at 0.1 ms: T h^4 / 180 (2 w)^4 max|P| is
    // below 1e-10 of the work here (w about 43 rad/s, both the excitation's
    // and the strut's); 1e-8 leaves room for the rounding of 20000 sums.
    assert!(e_in > 10.0, "{e_in}");
    assert!((e_in - quadrature).abs() < 1e-8 * e_in.abs(), "{e_in} {quadrature}");
    for zero in ["E_friction", "E_stop", "E_diode", "E_bat"] {
        assert_eq!(fmu.get(zero), 0.0, "{zero}");
    }
    // The balance with the damping's energy split as k_t / k_e says.
    let stored = fmu.get("E_stored");
    let p = ballscrew_ehsa::physics::Params::PAPER;
    let v_body0 = 0.3 + p.amplitude * p.excitation_pulsation();
    // z0 = 0: no spring energy at the start.
    let stored0 = 0.5 * p.m * v_body0 * v_body0 + 0.5 * p.added_mass() * 0.3 * 0.3;
    let dissipated = 2.0 * (fmu.get("E_load") + fmu.get("E_int"));
    assert!((dissipated + stored - stored0 - e_in).abs() < 1e-9 * e_in);
}

/// Ready to step with the extensions `reals` and `integers` on.
fn extended(reals: &[(&str, f64)], integers: &[(&str, i32)]) -> Fmu {
    let fmu = Fmu::instantiate("extended");
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    for &(name, value) in reals {
        assert_eq!(fmu.set(name, value), OK, "{name}");
    }
    for &(name, value) in integers {
        assert_eq!(set_integer(&fmu, name, value), OK, "{name}");
    }
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        OK,
        "{:?}",
        fmu.log.messages()
    );
    fmu
}

type Case = (
    &'static str,
    &'static [(&'static str, f64)],
    &'static [(&'static str, i32)],
);

/// The cases of physics/tests/data/extended_reference.txt
/// (python/ehsa_fmu/extended_reference.py).
const REFERENCE_CASES: [Case; 7] = [
    ("sticky", &[("F_c", 300.0), ("F_s", 400.0)], &[]),
    (
        "stops",
        &[("stroke_max", 0.05), ("k_stop", 1e6), ("c_stop", 500.0)],
        &[],
    ),
    ("battery", &[], &[("load_type", 2)]),
    ("coil_battery", &[("L_coil", 0.1)], &[("load_type", 2)]),
    ("power", &[], &[("efficiency_model", 1)]),
    ("power_battery", &[], &[("efficiency_model", 1), ("load_type", 2)]),
    (
        "power_sticky_coil_battery",
        &[("F_c", 300.0), ("F_s", 400.0), ("L_coil", 0.1)],
        &[("efficiency_model", 1), ("load_type", 2)],
    ),
];

#[test]
fn the_fmu_agrees_with_the_scipy_reference() {
    // solve_ivp (DOP853, rtol 1e-12) with event functions, restarted at each
    // switch: a few 1e-10 of each scale over 2 s (see the physics crate's
    // own comparison), so 1e-7 of the scale (z: 0.05 m, v: 2 m/s, energies:
    // E_in) is margin, not slack.
    let table = include_str!("../physics/tests/data/extended_reference.txt");
    let columns = [
        "z",
        "v",
        "E_in",
        "E_load",
        "E_int",
        "E_friction",
        "E_stop",
        "E_diode",
        "E_bat",
    ];
    let mut compared = 0;
    for (name, reals, integers) in REFERENCE_CASES {
        let fmu = extended(reals, integers);
        assert_ne!(get_integer(&fmu, "mode"), 0, "{name}");
        let h = 1e-3;
        let mut steps = 0;
        for line in table.lines().filter(|l| l.split(' ').next() == Some(name)) {
            let x: Vec<f64> = line.split(' ').skip(1).map(|w| w.parse().expect("a number")).collect();
            let target = (x[0] / h).round() as usize;
            fmu.run(target - steps, h);
            steps = target;
            for (k, column) in columns.iter().enumerate() {
                let scale = [0.05, 2.0][..].get(k).copied().unwrap_or(x[3]);
                let ours = fmu.get(column);
                assert!(
                    (ours - x[k + 1]).abs() < 1e-7 * scale,
                    "{name} at {} s, {column}: {ours} vs {}",
                    x[0],
                    x[k + 1]
                );
            }
            compared += 1;
        }
    }
    assert_eq!(compared, 28);
}

#[test]
fn the_extended_outputs_balance_and_agree_with_each_other() {
    // Every extension at once (as the physics crate's balance test), 2 s at 1 ms.
    let reals = [
        ("F_c", 300.0),
        ("F_s", 400.0),
        ("c_v", 50.0),
        ("stroke_max", 0.0015),
        ("k_stop", 1e6),
        ("c_stop", 500.0),
        ("L_coil", 0.01),
    ];
    let fmu = extended(&reals, &[("load_type", 2)]);
    let stored0 = fmu.get("E_stored");
    let p = ballscrew_ehsa::physics::Params::PAPER;
    let mut modes = std::collections::BTreeSet::new();
    for _ in 0..2000 {
        fmu.run(1, 1e-3);
        modes.insert(get_integer(&fmu, "mode"));
        // Newton on the body, and the strut's force split into its parts.
        let (a_body, f_base) = (fmu.get("a_body"), fmu.get("F_base"));
        assert!((p.m * a_body + f_base).abs() <= 1e-12 * f_base.abs().max(1.0));
        // The battery's circuit: no power into R_load.
        assert_eq!(fmu.get("P_load"), 0.0);
        let i = fmu.get("I");
        assert!((fmu.get("P_int") - i * i * p.r_int).abs() <= 1e-12 * fmu.get("P_int").max(1e-300));
    }
    // Stuck, sliding both ways, conducting and blocking all occur.
    assert!(modes.len() >= 4, "{modes:?}");
    let sum = ["E_load", "E_int", "E_friction", "E_stop", "E_diode", "E_bat"]
        .iter()
        .map(|n| fmu.get(n))
        .sum::<f64>()
        + fmu.get("E_stored")
        - stored0;
    let e_in = fmu.get("E_in");
    assert!(e_in > 1.0, "{e_in}");
    // The physics crate's bound for the balance over 20 s.
    assert!((sum - e_in).abs() < 1e-9 * e_in, "{sum} vs {e_in}");
    assert!(fmu.get("E_friction") > 0.0 && fmu.get("E_bat") > 0.0 && fmu.get("E_diode") > 0.0);
}

#[test]
fn without_extensions_the_outputs_are_the_linear_models() {
    // Same parameters, same inputs: the extended path is not taken, so the
    // linear FMU's values are bit for bit those with the extension starts.
    let plain = Fmu::ready(&[]);
    let off = extended(&[("V_bat", 24.0), ("k_stop", 5e5), ("c_stop", 10.0)], &[]);
    plain.run(500, 1e-3);
    off.run(500, 1e-3);
    for name in ["z", "v", "a", "F_b", "F_base", "P_load", "E_load", "E_in", "E_stored"] {
        assert_eq!(plain.get(name).to_bits(), off.get(name).to_bits(), "{name}");
    }
    assert_eq!(get_integer(&off, "mode"), 0);
}

/// Model Exchange with friction: the rod, stuck at rest, breaks away where
/// the inertial force of the base's sine (m A w^2 = 440 N at its peak)
/// passes F_s = 400 N, which an event indicator shows by its sign; sliding
/// against a force below F_s, a velocity the importer's solver has carried
/// past 0 turns the halt's indicator positive, and the event sets it to 0
/// (the rod sticks), saying that the continuous states changed.
#[test]
fn model_exchange_switches_regimes_at_its_event_indicators() {
    use fmu_conformance::model_exchange::{event_indicators, event_update, set_states, set_time, states};
    let fmu = Fmu::instantiate_as("me", 0);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    assert_eq!(fmu.set("F_c", 300.0), OK);
    assert_eq!(fmu.set("F_s", 400.0), OK);
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        OK,
        "{:?}",
        fmu.log.messages()
    );
    let (_, changed) = event_update(&fmu);
    assert!(!changed);
    assert_eq!(get_integer(&fmu, "mode") % 10, 2, "stuck at rest");
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, OK);
    // Stuck: the two break-away guards, the rest of the slots -1.
    let z = event_indicators(&fmu);
    assert!(z[0] < 0.0 && z[1] < 0.0 && z[2..].iter().all(|&g| g == -1.0), "{z:?}");
    // A quarter period in, the base's inertial force peaks above F_s.
    let w = 2.0 * std::f64::consts::PI * fmu.get("f");
    set_time(&fmu, 0.5 * std::f64::consts::PI / w);
    let z = event_indicators(&fmu);
    assert!(z[0] > 0.0 || z[1] > 0.0, "{z:?}");
    assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, OK);
    let (_, changed) = event_update(&fmu);
    assert!(!changed, "breaking away moves no state");
    let rod = get_integer(&fmu, "mode") % 10;
    assert!(rod == 1 || rod == 3, "sliding, not {rod}");
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, OK);
    // Sliding: the halt's guard, negative until the velocity turns.
    let sliding = if rod == 3 { 1.0 } else { -1.0 };
    let mut x = states(&fmu);
    let v = vr("v") as usize;
    let v_index = fmu_framework::continuous_states::<ballscrew_ehsa::BallScrewEhsa>()
        .iter()
        .position(|&(s, _)| s as usize == v)
        .unwrap();
    // Where the base's force (220 N, half its peak) is against the
    // sliding, and below F_s: the rod decelerates, and at rest it holds.
    let phase = if sliding > 0.0 { 7.0 } else { 1.0 } * std::f64::consts::PI / 6.0;
    set_time(&fmu, (2.0 * std::f64::consts::PI + phase) / w);
    x[v_index] = 0.01 * sliding;
    set_states(&fmu, &x);
    assert!(event_indicators(&fmu)[0] < 0.0);
    x[v_index] = -1e-12 * sliding;
    set_states(&fmu, &x);
    assert!(event_indicators(&fmu)[0] > 0.0);
    assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, OK);
    let (_, changed) = event_update(&fmu);
    assert!(changed, "the velocity was set to 0");
    assert_eq!(fmu.get("v"), 0.0);
    assert_eq!(states(&fmu)[v_index], 0.0);
    assert_eq!(get_integer(&fmu, "mode") % 10, 2, "stuck");
}

#[test]
fn extended_steps_beyond_the_piece_budget_are_discarded_unchanged() {
    let fmu = extended(&[("c_v", 10.0)], &[]);
    fmu.run(10, 1e-3);
    let before = fmu.get_all();
    assert_eq!(fmu.step(0.01, 1e6), DISCARD, "{:?}", fmu.log.messages());
    assert!(fmu.log.last().contains("at most"), "{}", fmu.log.last());
    let after = fmu.get_all();
    assert_eq!(
        before.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        after.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

/// With the extensions on, directional and output derivatives are the
/// current regime's. With viscous friction only, sliding,
/// `a = (-m y'' - k z - (c_eq + c_v) v) / m_eq`, so
/// `d a / d a_base = -m / m_eq`, `d F_base / d a_base = -m (1 - m / m_eq)`
/// and `a' = (m A w^3 cos(w t) - k v - (c_eq + c_v) a) / m_eq`; reading
/// them changes nothing.
#[test]
fn derivatives_with_extensions_on_are_the_regimes() {
    let fmu = extended(&[("c_v", 10.0)], &[]);
    fmu.run(10, 1e-3);
    let before: Vec<u64> = fmu.get_all().iter().map(|x| x.to_bits()).collect();
    let (m, m_eq, k, c_eq) = (fmu.get("m"), fmu.get("m_eq"), fmu.get("k"), fmu.get("c_eq"));
    let unknowns = [vr("a"), vr("F_base")];
    let mut d = [0.0; 2];
    let a_base = vr("a_base");
    let status = unsafe { fmi2GetDirectionalDerivative(fmu.c, unknowns.as_ptr(), 2, &a_base, 1, &1.0, d.as_mut_ptr()) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
    // The central difference of a function linear in a_base: exact but for
    // the rounding of the values over the 1e-5 move (1e-11 relative).
    let expected = [-m / m_eq, -m * (1.0 - m / m_eq)];
    for (got, want) in d.iter().zip(expected) {
        assert!((got - want).abs() <= 1e-9 * want.abs(), "{d:?} vs {expected:?}");
    }
    // Along the motion: z' = v, v' = a, and a' in closed form.
    let names = ["z", "v", "a"];
    let vrs = names.map(vr);
    let mut rates = [0.0; 3];
    let status =
        unsafe { fmi2GetRealOutputDerivatives(fmu.c, vrs.as_ptr(), 3, [1, 1, 1].as_ptr(), rates.as_mut_ptr()) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
    let (v, a) = (fmu.get("v"), fmu.get("a"));
    let (amplitude, w) = (fmu.get("A"), 2.0 * std::f64::consts::PI * fmu.get("f"));
    let jerk = (m * amplitude * w.powi(3) * (w * 0.01).cos() - k * v - (c_eq + 10.0) * a) / m_eq;
    // The sine's truncation over the +-1e-5 / w move, (1e-5)^2 / 6, and
    // the rounding of the values over it: 1e-9 relative.
    for (name, (got, want)) in names.iter().zip(rates.iter().zip([v, a, jerk])) {
        assert!((got - want).abs() <= 1e-9 * want.abs(), "{name}': {got} vs {want}");
    }
    let after: Vec<u64> = fmu.get_all().iter().map(|x| x.to_bits()).collect();
    assert_eq!(before, after, "a derivative moved the state");
}

#[test]
fn initialization_mode_shows_the_extended_outputs() {
    // From 10 mm of stroke the spring's 733 N beat 400 N of static friction:
    // the rod slides with 300 N of Coulomb friction against it, whatever mode
    // the FMU is in; the linear model would say -k z0 / m_eq.
    let fmu = Fmu::instantiate("init");
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    for (name, value) in [("z0", 0.01), ("F_c", 300.0), ("F_s", 400.0)] {
        assert_eq!(fmu.set(name, value), OK);
    }
    let p = ballscrew_ehsa::physics::Params::PAPER;
    let sliding = (-p.k * 0.01 + 300.0) / p.equivalent_mass();
    let names = ["a", "F_b", "F_base", "E_stored", "E_in", "I"];
    let before: Vec<f64> = names.iter().map(|n| fmu.get(n)).collect();
    assert!(
        (before[0] - sliding).abs() < 1e-12 * sliding.abs(),
        "{} vs {sliding}",
        before[0]
    );
    assert_eq!(get_integer(&fmu, "mode"), 321);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
    let after: Vec<f64> = names.iter().map(|n| fmu.get(n)).collect();
    assert_eq!(before, after);
}

#[test]
fn the_declared_configurations_switch_regimes_within_the_suites_runs() {
    // The conformance suite runs its allocation, thread and FMU-state checks
    // in each configuration over 100 to 10,000 steps of 1 ms: the regimes
    // must switch within the first second for the checks to cover the switching paths. Each
    // digit of `mode` (rod, stop, bridge) must take more than one value.
    use fmu_framework::Model;
    const INTEGERS: [&str; 2] = ["load_type", "efficiency_model"];
    let configs = ballscrew_ehsa::BallScrewEhsa::CONFIGURATIONS;
    assert!(configs.iter().any(|c| c.name == "all extensions on"));
    for config in configs {
        let reals: Vec<(&str, f64)> = config
            .values
            .iter()
            .copied()
            .filter(|(n, _)| !INTEGERS.contains(n))
            .collect();
        let integers: Vec<(&str, i32)> = config
            .values
            .iter()
            .filter(|(n, _)| INTEGERS.contains(n))
            .map(|&(n, x)| (n, x as i32))
            .collect();
        let fmu = extended(&reals, &integers);
        let (mut modes, mut changes, mut last) = (Vec::new(), 0, get_integer(&fmu, "mode"));
        for i in 0..1000 {
            assert_eq!(fmu.step(i as f64 * 1e-3, 1e-3), OK);
            let mode = get_integer(&fmu, "mode");
            changes += usize::from(mode != last);
            last = mode;
            modes.push(mode);
        }
        let digits = |k: u32| {
            let mut d: Vec<i32> = modes.iter().map(|m| m / 10i32.pow(k) % 10).collect();
            d.sort_unstable();
            d.dedup();
            d.len()
        };
        let all = config.name == "all extensions on";
        assert!(changes >= 10, "{}: {changes} changes: {modes:?}", config.name);
        assert!(digits(2) > 1, "{}: the bridge never switches: {modes:?}", config.name);
        if all {
            assert!(
                digits(0) > 1 && digits(1) > 1,
                "{}: rod or stop never switch: {modes:?}",
                config.name
            );
            // The power through the gearhead and the screw: forward,
            // back-driven (and none while stuck).
            assert!(
                digits(3) > 2 && digits(4) > 2,
                "{}: the power's direction never turns: {modes:?}",
                config.name
            );
        }
    }
}

#[test]
fn power_flow_balances_and_shows_its_directions_in_the_mode() {
    // efficiency_model 1 alone, 2 s at 1 ms: the transmission's losses are
    // E_friction, the rotor's kinetic energy is in E_stored.
    let fmu = extended(&[], &[("efficiency_model", 1)]);
    let stored0 = fmu.get("E_stored");
    let mut power_digits = std::collections::BTreeSet::new();
    for _ in 0..2000 {
        fmu.run(1, 1e-3);
        let mode = get_integer(&fmu, "mode");
        power_digits.insert((mode / 1000 % 10, mode / 10000));
    }
    // Forward and back-driven through each, at least both together.
    assert!(
        power_digits.contains(&(1, 1)) && power_digits.contains(&(2, 2)),
        "{power_digits:?}"
    );
    let sinks = ["E_load", "E_int", "E_friction"]
        .iter()
        .map(|n| fmu.get(n))
        .sum::<f64>();
    let e_in = fmu.get("E_in");
    assert!(fmu.get("E_friction") > 0.1 * e_in, "{}", fmu.get("E_friction"));
    // The physics crate's bound for the balance over 20 s.
    let error = (sinks + fmu.get("E_stored") - stored0 - e_in).abs();
    assert!(error < 1e-9 * e_in, "{error:e} of {e_in}");
}
