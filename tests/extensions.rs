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
