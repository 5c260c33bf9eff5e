//! BallScrewEHSA's own limits, through its exported functions: what the
//! conformance suite (generic over the model, in `conformance/`) cannot say
//! because it names this model's parameters and inputs. From the model's
//! tests/arguments.rs of before the suite.

use fmu_conformance::importer::{ERROR, OK};
use fmu_conformance::{Fmu, Reached, Target};
use fmu_framework::{Causality, Model, Variability};

/// The model under test, for the suite's importer.
struct Under;

impl Target for Under {
    type M = ballscrew_ehsa::BallScrewEhsa;
    const API: fmu_framework::ffi::Api = ballscrew_ehsa::fmi2::API;
    const API3: fmu_framework::ffi::Api3 = ballscrew_ehsa::fmi3::API;
    const MANIFEST_DIR: &'static str = ballscrew_ehsa::fmi2::MANIFEST_DIR;
}

type F = Fmu<Under>;

fn vr(name: &str) -> u32 {
    fmu_conformance::importer::vr::<Under>(name)
}

/// Every Real variable's value reference.
fn all() -> Vec<u32> {
    let table = <Under as Target>::M::variables();
    (0..table.len() as u32)
        .filter(|&i| table[i as usize].ty() == fmu_framework::Type::Real)
        .collect()
}

#[test]
fn parameters_beyond_the_numerical_range_are_an_error_not_a_nan() {
    // Each value finite and accepted on its own; together they overflow an
    // output. The FMU says which, rather than handing out inf or NaN.
    let all = all();
    let mut values = vec![0.0; all.len()];
    let fmu = F::instantiate("extreme");
    let api = fmu.api();
    assert_eq!(fmu.set("A", 1e300), OK);
    assert_eq!(fmu.set("f", 1e10), OK);
    assert_eq!(unsafe { (api.fmi2EnterInitializationMode)(fmu.c) }, OK);
    assert_eq!(
        unsafe { (api.fmi2GetReal)(fmu.c, all.as_ptr(), all.len(), values.as_mut_ptr()) },
        ERROR
    );
    assert!(fmu.log.last().contains("is not finite"), "{}", fmu.log.last());
    let fmu = F::instantiate("extreme");
    assert_eq!(fmu.set("A", 1e300), OK);
    assert_eq!(fmu.set("f", 1e10), OK);
    assert_eq!(unsafe { (api.fmi2EnterInitializationMode)(fmu.c) }, OK);
    assert_eq!(unsafe { (api.fmi2ExitInitializationMode)(fmu.c) }, ERROR);
    assert!(fmu.log.last().contains("is not finite"), "{}", fmu.log.last());
    // An input that overflows an output while stepping: refused when read.
    let fmu = F::driven_to(Reached::StepComplete);
    assert_eq!(fmu.set("a_base", f64::MAX), OK);
    let status = unsafe { (api.fmi2GetReal)(fmu.c, all.as_ptr(), all.len(), values.as_mut_ptr()) };
    assert_eq!(status, ERROR);
    assert!(fmu.log.last().contains("is not finite"), "{}", fmu.log.last());
    // A step the model cannot take (a stiffness beyond its range): fmi2Error.
    let fmu = F::ready(&[("k", 1e60)]);
    assert_eq!(fmu.step(0.0, 1e-3), ERROR);
    assert!(fmu.log.last().contains("fmi2DoStep"), "{}", fmu.log.last());
}

#[test]
fn an_extreme_frequency_does_not_hang_the_step() {
    let (done, wait) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let fmu = F::ready(&[("f", 1e100)]);
        let status = fmu.step(0.0, 1e-3);
        done.send(status).unwrap();
    });
    let status = wait
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("fmi2DoStep returned within 10 s");
    assert_eq!(status, ERROR);
}

#[test]
fn a_step_whose_end_overflows_the_time() {
    // From f64::MAX itself, without the sine (f = 0), whose phase 2 pi f t
    // there is not a number. (The suite starts at 1e300 for any model.)
    let fmu = F::instantiate("late");
    let api = fmu.api();
    assert_eq!(fmu.set("f", 0.0), OK);
    unsafe {
        assert_eq!((api.fmi2SetupExperiment)(fmu.c, 0, 0.0, f64::MAX, 0, 0.0), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(fmu.c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(fmu.c), OK, "{:?}", fmu.log.messages());
    }
    let before = fmu.values();
    assert_eq!(fmu.step(f64::MAX, f64::MAX), ERROR);
    assert!(fmu.log.last().contains("not a finite time"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
}

/// A refused call on a fresh instance in `state`: fmi2Error, a message that
/// says each of `says`, no value changed.
fn refused(state: Reached, what: &str, says: &[&str], call: impl Fn(&F) -> i32) {
    let fmu = F::driven_to(state);
    let before = fmu.values();
    assert_eq!(call(&fmu), ERROR, "{what} in {state:?}: {:?}", fmu.log.messages());
    let message = fmu.log.last();
    for s in says {
        assert!(
            message.contains(s),
            "{what} in {state:?}: \"{message}\" does not say \"{s}\""
        );
    }
    assert_eq!(fmu.values(), before, "{what} in {state:?} changed the instance");
}

#[test]
fn the_rules_of_the_parameters_and_inputs() {
    // The rule each of these variables has (the suite checks every rule as
    // the table states it; this, that the table states these).
    for (state, name, value, why) in [
        (Reached::Instantiated, "m", 0.0, "must be > 0"),
        (Reached::Instantiated, "k", -1.0, "must be >= 0"),
        (Reached::Instantiated, "eta_g", 1.0 + f64::EPSILON, "must be in (0, 1]"),
        (Reached::Instantiated, "A", f64::NAN, "must be finite"),
        (Reached::InitializationMode, "f", -1e-300, "must be >= 0"),
        (Reached::InitializationMode, "lead", f64::INFINITY, "must be finite"),
        (Reached::InitializationMode, "z0", f64::NEG_INFINITY, "must be finite"),
        (Reached::StepComplete, "R_load", -1e-9, "must be >= 0"),
        (Reached::StepComplete, "R_load", f64::NAN, "must be finite"),
        (Reached::StepComplete, "y_base", f64::INFINITY, "must be finite"),
        (Reached::StepComplete, "v_base", f64::NAN, "must be finite"),
        (Reached::StepComplete, "a_base", f64::NEG_INFINITY, "must be finite"),
    ] {
        refused(state, name, &[name, why, "was not applied"], |f| unsafe {
            // With a valid value first: neither is applied.
            let vrs = [vr(name), vr(name)];
            let ok = if name == "m" { 30.0 } else { 0.5 };
            (f.api().fmi2SetReal)(f.c, vrs.as_ptr(), 2, [ok, value].as_ptr())
        });
    }
    // Input derivatives up to order 2, of a_base.
    for (value, order, why) in [
        (f64::NAN, 1, "is not finite"),
        (f64::INFINITY, 2, "is not finite"),
        (1.0, 0, "order 0"),
        (1.0, 3, "order 3"),
        (1.0, -1, "order -1"),
    ] {
        refused(
            Reached::StepComplete,
            "fmi2SetRealInputDerivatives",
            &["a_base", why],
            |f| unsafe {
                let vrs = [vr("a_base"), vr("a_base")];
                (f.api().fmi2SetRealInputDerivatives)(f.c, vrs.as_ptr(), 2, [1, order].as_ptr(), [0.5, value].as_ptr())
            },
        );
    }
    // The load resistance is held over a step, whatever its derivative says.
    refused(
        Reached::StepComplete,
        "R_load is held over a step",
        &["R_load is held constant"],
        |f| unsafe { (f.api().fmi2SetRealInputDerivatives)(f.c, &vr("R_load"), 1, &1, &1.0) },
    );
    // Its derivative 0 is no change, and accepted.
    let fmu = F::driven_to(Reached::StepComplete);
    let status = unsafe { (fmu.api().fmi2SetRealInputDerivatives)(fmu.c, &vr("R_load"), 1, &1, &0.0) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
}

#[test]
fn thirty_fixed_parameters_and_forty_two_unknowns() {
    // No tunable parameters: every parameter is fixed after
    // fmi2ExitInitializationMode (the paper's 16 and the extensions' 14);
    // outputs and calculated parameters are never set (28, and the
    // extensions' Model Exchange rows: the coil current and its rate, four
    // powers, eight exit guards); four inputs.
    let table = <Under as Target>::M::variables();
    let count =
        |f: &dyn Fn(Causality, Variability) -> bool| table.iter().filter(|v| f(v.causality, v.variability)).count();
    assert_eq!(count(&|c, v| c == Causality::Parameter && v == Variability::Fixed), 30);
    assert_eq!(count(&|c, _| c == Causality::Parameter), 30);
    assert_eq!(
        count(&|c, _| matches!(c, Causality::Output | Causality::CalculatedParameter)),
        42
    );
    assert_eq!(count(&|c, _| c == Causality::Input), 4);
}
