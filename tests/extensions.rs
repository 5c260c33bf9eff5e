//! The opt-in extensions through the exported C API (issue 12): their
//! parameters refused one by one by the table's rules, together when
//! initialization ends; the outputs and the extended stepper.
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::fmi2::*;
use common::*;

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
    refused_together(
        &[],
        &[("efficiency_model", 1)],
        &["efficiency_model = 1", "not implemented"],
    );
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
