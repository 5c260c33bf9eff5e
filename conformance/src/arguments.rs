//! Every argument of the C API that can be wrong, on a fresh instance each:
//! the call returns fmi2Error, logs a message that names the problem, does
//! not crash and changes none of the instance's values (compared through its
//! serialized FMU state, which holds every parameter, input, derivative and
//! the internal state). tests/fmi_api.rs has the first cases of several of
//! these; this file adds the rest and the "no state change" checks.
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::ExportedModel;
use ballscrew_ehsa::fmi::Model;
use ballscrew_ehsa::fmi::ffi::exports::*;
use ballscrew_ehsa::fmi::ffi::{fmi2Component, fmi2FMUstate, fmi2Status, fmi2String};
use common::*;
use std::ptr;

type Call = Box<dyn Fn(&Fmu) -> fmi2Status>;

/// A refused call: where it is made, what it is, what the log must say.
struct Case {
    state: Reached,
    what: &'static str,
    call: Call,
    says: Vec<String>,
}

fn case(state: Reached, what: &'static str, says: &[&str], call: impl Fn(&Fmu) -> fmi2Status + 'static) -> Case {
    Case {
        state,
        what,
        call: Box::new(call),
        says: says.iter().map(|s| s.to_string()).collect(),
    }
}

/// Runs each case on a fresh instance: fmi2Error, the message, no change.
fn check(cases: Vec<Case>) {
    for Case {
        state,
        what,
        call,
        says,
    } in cases
    {
        let fmu = Fmu::driven_to(state);
        let before = fmu.values();
        let status = call(&fmu);
        assert_eq!(status, ERROR, "{what} in {state:?}: {:?}", fmu.log.messages());
        let message = fmu.log.last();
        for s in &says {
            assert!(
                message.contains(s.as_str()),
                "{what} in {state:?}: \"{message}\" does not say \"{s}\""
            );
        }
        assert_eq!(fmu.values(), before, "{what} in {state:?} changed the instance");
        // Still usable: Reset, or fmi2SetFMUstate, recovers.
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    }
}

const STEPPING: Reached = Reached::StepComplete;

#[test]
fn null_arrays_with_nonzero_lengths() {
    check(vec![
        case(
            STEPPING,
            "fmi2GetReal(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2GetReal(f.c, &vr("z"), 1, ptr::null_mut()) },
        ),
        case(STEPPING, "fmi2SetReal(vr = NULL)", &["vr[] is NULL"], |f| unsafe {
            fmi2SetReal(f.c, null(), 1, &1.0)
        }),
        case(
            STEPPING,
            "fmi2SetReal(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2SetReal(f.c, &vr("R_load"), 1, null()) },
        ),
        case(STEPPING, "fmi2GetInteger(vr = NULL)", &["vr[] is NULL"], |f| unsafe {
            let mut i = 0;
            fmi2GetInteger(f.c, null(), 1, &mut i)
        }),
        case(
            STEPPING,
            "fmi2SetInteger(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2SetInteger(f.c, &vr("R_load"), 1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetBoolean(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2GetBoolean(f.c, &0, 1, ptr::null_mut()) },
        ),
        case(STEPPING, "fmi2SetBoolean(vr = NULL)", &["vr[] is NULL"], |f| unsafe {
            fmi2SetBoolean(f.c, null(), 3, &1)
        }),
        case(
            STEPPING,
            "fmi2GetString(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2GetString(f.c, &0, 1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetString(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2SetString(f.c, &0, 1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(vUnknown_ref = NULL)",
            &["vUnknown_ref[] is NULL"],
            |f| unsafe {
                let mut d = 0.0;
                fmi2GetDirectionalDerivative(f.c, null(), 1, &vr("a_base"), 1, &1.0, &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(vKnown_ref = NULL)",
            &["vKnown_ref[] is NULL"],
            |f| unsafe {
                let mut d = 0.0;
                fmi2GetDirectionalDerivative(f.c, &vr("a"), 1, null(), 1, &1.0, &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(dvKnown = NULL)",
            &["dvKnown[] is NULL"],
            |f| unsafe {
                let mut d = 0.0;
                fmi2GetDirectionalDerivative(f.c, &vr("a"), 1, &vr("a_base"), 1, null(), &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(dvUnknown = NULL)",
            &["dvUnknown[] is NULL"],
            |f| unsafe { fmi2GetDirectionalDerivative(f.c, &vr("a"), 1, &vr("a_base"), 1, &1.0, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetRealInputDerivatives(order = NULL)",
            &["order[] is NULL"],
            |f| unsafe { fmi2SetRealInputDerivatives(f.c, &vr("a_base"), 1, null(), &1.0) },
        ),
        case(
            STEPPING,
            "fmi2SetRealInputDerivatives(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2SetRealInputDerivatives(f.c, &vr("a_base"), 1, &1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetRealOutputDerivatives(vr = NULL)",
            &["vr[] is NULL"],
            |f| unsafe {
                let mut d = 0.0;
                fmi2GetRealOutputDerivatives(f.c, null(), 1, &1, &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetRealOutputDerivatives(value = NULL)",
            &["value[] is NULL"],
            |f| unsafe { fmi2GetRealOutputDerivatives(f.c, &vr("z"), 1, &1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetDebugLogging(categories = NULL)",
            &["categories[] is NULL"],
            |f| unsafe { fmi2SetDebugLogging(f.c, 1, 2, null()) },
        ),
        case(
            STEPPING,
            "fmi2SetDebugLogging(categories[1] = NULL)",
            &["categories[1] is NULL"],
            |f| unsafe {
                let entries: [fmi2String; 2] = [c"logCalls".as_ptr(), ptr::null()];
                fmi2SetDebugLogging(f.c, 1, 2, entries.as_ptr())
            },
        ),
        case(
            STEPPING,
            "fmi2GetFMUstate(FMUstate = NULL)",
            &["FMUstate is NULL"],
            |f| unsafe { fmi2GetFMUstate(f.c, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2FreeFMUstate(FMUstate = NULL)",
            &["FMUstate is NULL"],
            |f| unsafe { fmi2FreeFMUstate(f.c, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetFMUstate(NULL)",
            &["the FMU state is NULL"],
            |f| unsafe { fmi2SetFMUstate(f.c, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SerializedFMUstateSize(size = NULL)",
            &["size is NULL"],
            |f| unsafe { fmi2SerializedFMUstateSize(f.c, f.state(), ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SerializeFMUstate(serializedState = NULL)",
            &["serializedState[] is NULL"],
            |f| unsafe {
                let s = f.state();
                let size = f.serialize(s).len();
                fmi2SerializeFMUstate(f.c, s, ptr::null_mut(), size)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate(serializedState = NULL)",
            &["serializedState[] is NULL"],
            |f| unsafe {
                let mut s: fmi2FMUstate = ptr::null_mut();
                fmi2DeSerializeFMUstate(f.c, null(), 10, &mut s)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate(FMUstate = NULL)",
            &["FMUstate is NULL"],
            |f| unsafe {
                let bytes = f.serialize(f.state());
                fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), ptr::null_mut())
            },
        ),
        case(
            STEPPING,
            "fmi2GetStatus(value = NULL)",
            &["value is NULL"],
            |f| unsafe { fmi2GetStatus(f.c, 0, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetRealStatus(value = NULL)",
            &["value is NULL"],
            |f| unsafe { fmi2GetRealStatus(f.c, 2, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetBooleanStatus(value = NULL)",
            &["value is NULL"],
            |f| unsafe { fmi2GetBooleanStatus(f.c, 3, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetStringStatus(value = NULL)",
            &["value is NULL"],
            |f| unsafe { fmi2GetStringStatus(f.c, 1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetIntegerStatus(value = NULL)",
            &["value is NULL"],
            |f| unsafe { fmi2GetIntegerStatus(f.c, 0, ptr::null_mut()) },
        ),
    ]);
}

#[test]
fn unknown_value_references() {
    let n = ExportedModel::variables().len() as u32;
    for bad in [n, 999, u32::MAX] {
        let says: &'static [&'static str] =
            Box::leak(vec![&*format!("unknown value reference {bad}").leak()].into_boxed_slice());
        check(vec![
            case(STEPPING, "fmi2GetReal", says, move |f| unsafe {
                let vrs = [vr("z"), bad];
                let mut x = [0.0; 2];
                fmi2GetReal(f.c, vrs.as_ptr(), 2, x.as_mut_ptr())
            }),
            case(Reached::InitializationMode, "fmi2SetReal", says, move |f| unsafe {
                // The first one valid: none of the two is applied.
                let vrs = [vr("m"), bad];
                fmi2SetReal(f.c, vrs.as_ptr(), 2, [30.0, 1.0].as_ptr())
            }),
            case(STEPPING, "fmi2GetInteger", says, move |f| unsafe {
                let mut i = 0;
                fmi2GetInteger(f.c, &bad, 1, &mut i)
            }),
            case(STEPPING, "fmi2SetInteger", says, move |f| unsafe {
                fmi2SetInteger(f.c, &bad, 1, &1)
            }),
            case(STEPPING, "fmi2SetBoolean", says, move |f| unsafe {
                fmi2SetBoolean(f.c, &bad, 1, &1)
            }),
            case(STEPPING, "fmi2GetString", says, move |f| unsafe {
                let mut s: fmi2String = ptr::null();
                fmi2GetString(f.c, &bad, 1, &mut s)
            }),
            case(
                STEPPING,
                "fmi2GetDirectionalDerivative (unknown)",
                says,
                move |f| unsafe {
                    let mut d = 0.0;
                    fmi2GetDirectionalDerivative(f.c, &bad, 1, &vr("a_base"), 1, &1.0, &mut d)
                },
            ),
            case(
                STEPPING,
                "fmi2GetDirectionalDerivative (known)",
                says,
                move |f| unsafe {
                    let mut d = 0.0;
                    fmi2GetDirectionalDerivative(f.c, &vr("a"), 1, &bad, 1, &1.0, &mut d)
                },
            ),
            case(STEPPING, "fmi2SetRealInputDerivatives", says, move |f| unsafe {
                let vrs = [vr("a_base"), bad];
                fmi2SetRealInputDerivatives(f.c, vrs.as_ptr(), 2, [1, 1].as_ptr(), [1.0, 1.0].as_ptr())
            }),
            case(STEPPING, "fmi2GetRealOutputDerivatives", says, move |f| unsafe {
                let mut d = 0.0;
                fmi2GetRealOutputDerivatives(f.c, &bad, 1, &1, &mut d)
            }),
        ]);
    }
}

#[test]
fn wrong_types() {
    // A Real variable through the Integer, Boolean and String calls.
    check(vec![
        case(
            STEPPING,
            "fmi2SetInteger(R_load)",
            &["R_load", "is a Real, not an Integer"],
            |f| unsafe { fmi2SetInteger(f.c, &vr("R_load"), 1, &100) },
        ),
        case(
            Reached::Instantiated,
            "fmi2SetInteger(m)",
            &["m (value reference 0) is a Real, not an Integer"],
            |f| unsafe { fmi2SetInteger(f.c, &vr("m"), 1, &30) },
        ),
        case(
            STEPPING,
            "fmi2GetInteger(z)",
            &["z", "is a Real, not an Integer"],
            |f| unsafe {
                let mut i = 0;
                fmi2GetInteger(f.c, &vr("z"), 1, &mut i)
            },
        ),
        case(
            STEPPING,
            "fmi2SetBoolean(R_load)",
            &["R_load", "is a Real, not a Boolean"],
            |f| unsafe { fmi2SetBoolean(f.c, &vr("R_load"), 1, &1) },
        ),
        case(
            STEPPING,
            "fmi2GetBoolean(z)",
            &["z", "is a Real, not a Boolean"],
            |f| unsafe {
                let mut b = 0;
                fmi2GetBoolean(f.c, &vr("z"), 1, &mut b)
            },
        ),
        case(
            STEPPING,
            "fmi2SetString(R_load)",
            &["R_load", "is a Real, not a String"],
            |f| unsafe { fmi2SetString(f.c, &vr("R_load"), 1, &c"490".as_ptr()) },
        ),
        case(
            STEPPING,
            "fmi2GetString(z)",
            &["z", "is a Real, not a String"],
            |f| unsafe {
                let mut s: fmi2String = ptr::null();
                fmi2GetString(f.c, &vr("z"), 1, &mut s)
            },
        ),
    ]);
}

#[test]
fn causality_and_variability() {
    // There are no tunable parameters: every parameter is fixed after
    // fmi2ExitInitializationMode. Outputs and calculated parameters are never set.
    let mut cases = Vec::new();
    for (i, var) in ExportedModel::variables().iter().enumerate() {
        let vr = i as u32;
        let name = var.name;
        use ballscrew_ehsa::fmi::Causality::*;
        match var.causality {
            Parameter => cases.push(case(
                STEPPING,
                name,
                &["before fmi2ExitInitializationMode"],
                move |f| unsafe { fmi2SetReal(f.c, &vr, 1, &1.0) },
            )),
            Output | CalculatedParameter => {
                for state in [Reached::Instantiated, Reached::InitializationMode, STEPPING] {
                    cases.push(case(state, name, &["cannot be set"], move |f| unsafe {
                        fmi2SetReal(f.c, &vr, 1, &1.0)
                    }));
                }
            }
            Input => {}
        }
    }
    assert_eq!(cases.len(), 16 + 3 * 21);
    check(cases);
}

#[test]
fn values_out_of_range() {
    let mut cases = Vec::new();
    for (state, name, value, why) in [
        (Reached::Instantiated, "m", 0.0, "must be > 0"),
        (Reached::Instantiated, "k", -1.0, "must be >= 0"),
        (Reached::Instantiated, "eta_g", 1.0 + f64::EPSILON, "must be in (0, 1]"),
        (Reached::Instantiated, "A", f64::NAN, "must be finite"),
        (Reached::InitializationMode, "f", -1e-300, "must be >= 0"),
        (Reached::InitializationMode, "lead", f64::INFINITY, "must be finite"),
        (Reached::InitializationMode, "z0", f64::NEG_INFINITY, "must be finite"),
        (STEPPING, "R_load", -1e-9, "must be >= 0"),
        (STEPPING, "R_load", f64::NAN, "must be finite"),
        (STEPPING, "y_base", f64::INFINITY, "must be finite"),
        (STEPPING, "v_base", f64::NAN, "must be finite"),
        (STEPPING, "a_base", f64::NEG_INFINITY, "must be finite"),
    ] {
        let says = &[name, why, "was not applied"];
        cases.push(case(state, name, says, move |f| unsafe {
            // With a valid value first: neither is applied.
            let vrs = [vr(name), vr(name)];
            let ok = if name == "m" { 30.0 } else { 0.5 };
            fmi2SetReal(f.c, vrs.as_ptr(), 2, [ok, value].as_ptr())
        }));
    }
    for (value, order, why) in [
        (f64::NAN, 1, "is not finite"),
        (f64::INFINITY, 2, "is not finite"),
        (1.0, 0, "order 0"),
        (1.0, 3, "order 3"),
        (1.0, -1, "order -1"),
    ] {
        let says = &["a_base", why];
        cases.push(case(STEPPING, "fmi2SetRealInputDerivatives", says, move |f| unsafe {
            let vrs = [vr("a_base"), vr("a_base")];
            fmi2SetRealInputDerivatives(f.c, vrs.as_ptr(), 2, [1, order].as_ptr(), [0.5, value].as_ptr())
        }));
    }
    cases.push(case(
        STEPPING,
        "input derivative of a non-input",
        &["z", "is not an input"],
        |f| unsafe { fmi2SetRealInputDerivatives(f.c, &vr("z"), 1, &1, &1.0) },
    ));
    cases.push(case(
        STEPPING,
        "R_load is held over a step",
        &["R_load is held constant"],
        |f| unsafe { fmi2SetRealInputDerivatives(f.c, &vr("R_load"), 1, &1, &1.0) },
    ));
    cases.push(case(STEPPING, "a NaN seed", &["seed NaN", "a_base"], |f| unsafe {
        let mut d = 0.0;
        fmi2GetDirectionalDerivative(f.c, &vr("a"), 1, &vr("a_base"), 1, &f64::NAN, &mut d)
    }));
    cases.push(case(
        STEPPING,
        "a parameter as a known after initialization",
        &["m", "not a known"],
        |f| unsafe {
            let mut d = 0.0;
            fmi2GetDirectionalDerivative(f.c, &vr("a"), 1, &vr("m"), 1, &1.0, &mut d)
        },
    ));
    cases.push(case(
        STEPPING,
        "an input as an unknown",
        &["R_load", "not an unknown"],
        |f| unsafe {
            let mut d = 0.0;
            fmi2GetDirectionalDerivative(f.c, &vr("R_load"), 1, &vr("a_base"), 1, &1.0, &mut d)
        },
    ));
    cases.push(case(
        STEPPING,
        "an output derivative of order 2",
        &["order 2", "z"],
        |f| unsafe {
            let mut d = 0.0;
            fmi2GetRealOutputDerivatives(f.c, &vr("z"), 1, &2, &mut d)
        },
    ));
    check(cases);
}

#[test]
fn communication_steps() {
    // After `driven_to`, the FMU's time is 10 * 1 ms.
    let t = 10.0 * 1e-3;
    let mut cases = Vec::new();
    for h in [
        0.0,
        -0.0,
        -1e-3,
        -f64::MIN_POSITIVE,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        cases.push(case(
            STEPPING,
            "communicationStepSize",
            &["communicationStepSize", "must be finite and > 0"],
            move |f| f.step(t, h),
        ));
    }
    for from in [
        0.0,
        t - 1e-3,
        t + 1e-3,
        t * (1.0 + 1e-9),
        t + 1e-12,
        f64::NAN,
        f64::INFINITY,
    ] {
        cases.push(case(
            STEPPING,
            "currentCommunicationPoint",
            &["currentCommunicationPoint", "is not the FMU's time"],
            move |f| f.step(from, 1e-3),
        ));
    }
    check(cases);
    // A step whose end overflows the time (from a start time near the top;
    // without the sine, whose phase there is not a number).
    let fmu = Fmu::instantiate("late");
    assert_eq!(fmu.set("f", 0.0), OK);
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, f64::MAX, 0, 0.0), OK);
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    let before = fmu.values();
    assert_eq!(fmu.step(f64::MAX, f64::MAX), ERROR);
    assert!(fmu.log.last().contains("not a finite time"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
    // Within the rounding of the importer's arithmetic (1000 ulps): accepted.
    let fmu = Fmu::driven_to(STEPPING);
    assert_eq!(fmu.step(t * (1.0 + 500.0 * f64::EPSILON), 1e-3), OK);
    // A stopTime is kept: a step past it is refused, one up to it is not.
    let fmu = Fmu::instantiate("stop");
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 0.5), OK);
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    assert_eq!(fmu.step(0.0, 0.25), OK);
    let before = fmu.values();
    assert_eq!(fmu.step(0.25, 0.5), ERROR);
    assert!(fmu.log.last().contains("passes the stopTime 0.5"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
}

#[test]
fn no_set_fmu_state_prior_to_current_point_either_value() {
    // The flag promises the master will not roll back; the FMU keeps no
    // history either way, so every value is accepted and gives the same run.
    let runs: Vec<Vec<f64>> = [0, 1, 2, -1]
        .into_iter()
        .map(|flag| {
            let fmu = Fmu::driven_to(STEPPING);
            for i in 10..110 {
                let t = i as f64 * 1e-3;
                let status = unsafe { fmi2DoStep(fmu.c, t, (i + 1) as f64 * 1e-3 - t, flag) };
                assert_eq!(status, OK, "flag {flag}: {:?}", fmu.log.messages());
            }
            fmu.get_all()
        })
        .collect();
    assert!(runs.windows(2).all(|w| w[0] == w[1]));
    // And a rollback after a step that said "no rollback" still works (the
    // flag is a promise of the master, not a limit of the FMU).
    let fmu = Fmu::driven_to(STEPPING);
    let saved = fmu.state();
    let at = fmu.values();
    assert_eq!(unsafe { fmi2DoStep(fmu.c, 10.0 * 1e-3, 1e-3, 1) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(fmu.values(), at);
}

#[test]
fn setup_experiment_arguments() {
    let mut cases = Vec::new();
    for (start, stop_defined, stop, why) in [
        (f64::NAN, 0, 0.0, "startTime = NaN is not finite"),
        (f64::INFINITY, 0, 0.0, "startTime = inf is not finite"),
        (1.0, 1, 0.5, "stopTime = 0.5 is not finite and >= startTime = 1"),
        (0.0, 1, f64::NAN, "stopTime = NaN"),
        (0.0, 1, f64::INFINITY, "stopTime = inf"),
    ] {
        cases.push(case(
            Reached::Instantiated,
            "fmi2SetupExperiment",
            &[why],
            move |f| unsafe { fmi2SetupExperiment(f.c, 0, 0.0, start, stop_defined, stop) },
        ));
    }
    check(cases);
    // An undefined stopTime is not looked at.
    let fmu = Fmu::instantiate("stop");
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, f64::NAN, 0.0, 0, f64::NAN) }, OK);
}

#[test]
fn fmu_state_arguments() {
    check(vec![
        case(
            STEPPING,
            "a freed FMU state",
            &["is not an FMU state of this instance (or was freed)"],
            |f| unsafe {
                let mut s = f.state();
                assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
                let stale = f.state(); // may reuse the address: freed and taken again is fine
                let mut other = stale;
                fmi2FreeFMUstate(f.c, &mut other);
                fmi2SetFMUstate(f.c, stale)
            },
        ),
        case(
            STEPPING,
            "another instance's FMU state",
            &["is not an FMU state of this instance"],
            |f| unsafe {
                let other = Fmu::driven_to(STEPPING);
                let s = other.state();
                let status = fmi2SetFMUstate(f.c, s);
                drop(other);
                status
            },
        ),
        case(
            STEPPING,
            "a pointer that is no FMU state",
            &["is not an FMU state of this instance"],
            |f| unsafe {
                let mut fake = [0u64; 64];
                fmi2SetFMUstate(f.c, fake.as_mut_ptr().cast())
            },
        ),
        case(
            STEPPING,
            "fmi2GetFMUstate into a slot holding a foreign pointer",
            &["is neither NULL nor an FMU state of this instance"],
            |f| unsafe {
                let mut fake = [0u64; 64];
                let mut slot: fmi2FMUstate = fake.as_mut_ptr().cast();
                fmi2GetFMUstate(f.c, &mut slot)
            },
        ),
        case(
            STEPPING,
            "fmi2FreeFMUstate of a foreign pointer",
            &["is not an FMU state of this instance"],
            |f| unsafe {
                let mut fake = [0u64; 64];
                let mut slot: fmi2FMUstate = fake.as_mut_ptr().cast();
                fmi2FreeFMUstate(f.c, &mut slot)
            },
        ),
        case(
            STEPPING,
            "fmi2SerializeFMUstate with a wrong size",
            &["size = ", "fmi2SerializedFMUstateSize"],
            |f| unsafe {
                let s = f.state();
                let size = f.serialize(s).len();
                let mut bytes = vec![0u8; size + 1];
                fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr().cast(), size + 1)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate of nothing",
            &["not a serialized FMU state of this FMU"],
            |f| unsafe {
                let mut s: fmi2FMUstate = ptr::null_mut();
                fmi2DeSerializeFMUstate(f.c, c"".as_ptr(), 0, &mut s)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate of a state of another FMU",
            &["not of this FMU"],
            |f| unsafe {
                let mut bytes = f.serialized_now();
                // The GUID's first hex digit, another one.
                let at = fmi_state_offset(&bytes) - ExportedModel::guid().len() + 1;
                bytes[at] = if bytes[at] == b'0' { b'1' } else { b'0' };
                let mut s: fmi2FMUstate = ptr::null_mut();
                fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
            },
        ),
    ]);
}

#[test]
fn status_kinds() {
    check(vec![
        case(STEPPING, "kind 99", &["99 is not an fmi2StatusKind"], |f| unsafe {
            let mut x = 0.0;
            fmi2GetRealStatus(f.c, 99, &mut x)
        }),
        case(STEPPING, "kind -1", &["-1 is not an fmi2StatusKind"], |f| unsafe {
            let mut s = 0;
            fmi2GetStatus(f.c, -1, &mut s)
        }),
        case(
            STEPPING,
            "a Real kind through fmi2GetStatus",
            &["LastSuccessfulTime is not a status of type fmi2Status"],
            |f| unsafe {
                let mut s = 0;
                fmi2GetStatus(f.c, 2, &mut s)
            },
        ),
        case(
            STEPPING,
            "an unknown log category",
            &["unknown log category \"logEverything\""],
            |f| unsafe { fmi2SetDebugLogging(f.c, 1, 1, [c"logEverything".as_ptr()].as_ptr()) },
        ),
    ]);
}

/// Every function that takes an instance, called with `c`.
fn every_call(c: fmi2Component) -> Vec<(&'static str, fmi2Status)> {
    let mut x = [0.0; 4];
    let mut i = [0; 4];
    let mut s: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    let mut text: fmi2String = ptr::null();
    let vrs = [0u32, 20];
    unsafe {
        vec![
            ("fmi2SetDebugLogging", fmi2SetDebugLogging(c, 1, 0, null())),
            ("fmi2SetupExperiment", fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)),
            ("fmi2EnterInitializationMode", fmi2EnterInitializationMode(c)),
            ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
            ("fmi2Terminate", fmi2Terminate(c)),
            ("fmi2Reset", fmi2Reset(c)),
            ("fmi2GetReal", fmi2GetReal(c, vrs.as_ptr(), 2, x.as_mut_ptr())),
            ("fmi2GetInteger", fmi2GetInteger(c, vrs.as_ptr(), 0, i.as_mut_ptr())),
            ("fmi2GetBoolean", fmi2GetBoolean(c, vrs.as_ptr(), 0, i.as_mut_ptr())),
            ("fmi2GetString", fmi2GetString(c, vrs.as_ptr(), 0, &mut text)),
            ("fmi2SetReal", fmi2SetReal(c, vrs.as_ptr(), 1, x.as_ptr())),
            ("fmi2SetInteger", fmi2SetInteger(c, vrs.as_ptr(), 0, i.as_ptr())),
            ("fmi2SetBoolean", fmi2SetBoolean(c, vrs.as_ptr(), 0, i.as_ptr())),
            ("fmi2SetString", fmi2SetString(c, vrs.as_ptr(), 0, &text)),
            ("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut s)),
            ("fmi2SetFMUstate", fmi2SetFMUstate(c, s)),
            ("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut s)),
            (
                "fmi2SerializedFMUstateSize",
                fmi2SerializedFMUstateSize(c, s, &mut size),
            ),
            ("fmi2SerializeFMUstate", fmi2SerializeFMUstate(c, s, ptr::null_mut(), 0)),
            ("fmi2DeSerializeFMUstate", fmi2DeSerializeFMUstate(c, null(), 0, &mut s)),
            (
                "fmi2GetDirectionalDerivative",
                fmi2GetDirectionalDerivative(c, &22, 1, &19, 1, &1.0, x.as_mut_ptr()),
            ),
            (
                "fmi2SetRealInputDerivatives",
                fmi2SetRealInputDerivatives(c, &19, 1, &1, &1.0),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                fmi2GetRealOutputDerivatives(c, &20, 1, &1, x.as_mut_ptr()),
            ),
            ("fmi2DoStep", fmi2DoStep(c, 0.0, 1e-3, 0)),
            ("fmi2CancelStep", fmi2CancelStep(c)),
            ("fmi2GetStatus", fmi2GetStatus(c, 0, i.as_mut_ptr())),
            ("fmi2GetRealStatus", fmi2GetRealStatus(c, 2, x.as_mut_ptr())),
            ("fmi2GetIntegerStatus", fmi2GetIntegerStatus(c, 0, i.as_mut_ptr())),
            ("fmi2GetBooleanStatus", fmi2GetBooleanStatus(c, 3, i.as_mut_ptr())),
            ("fmi2GetStringStatus", fmi2GetStringStatus(c, 1, &mut text)),
        ]
    }
}

#[test]
fn null_and_foreign_instances() {
    // NULL, a pointer to memory that is no instance, and a misaligned one:
    // every call refuses them without touching more than the cookie word.
    let mut foreign = vec![0u64; 1024];
    let misaligned = unsafe { foreign.as_mut_ptr().cast::<u8>().add(1) }.cast();
    for c in [ptr::null_mut(), foreign.as_mut_ptr().cast(), misaligned] {
        let results = every_call(c);
        assert_eq!(results.len(), 30);
        for (name, status) in results {
            assert_eq!(status, ERROR, "{name} on {c:p}");
        }
        unsafe { fmi2FreeInstance(c) };
    }
    assert!(
        foreign.iter().all(|&w| w == 0),
        "nothing was written to the foreign memory"
    );
}

#[test]
fn instantiate_arguments() {
    let log = Log::default();
    let functions = callbacks(&log);
    let guid = guid();
    let try_with = |name: fmi2String, fmu_type: i32, guid: fmi2String, resources: fmi2String| unsafe {
        let c = fmi2Instantiate(name, fmu_type, guid, resources, &functions, 0, 0);
        let made = !c.is_null();
        fmi2FreeInstance(c);
        made
    };
    let name = c"i".as_ptr();
    for (fmu_type, why) in [
        (0, "Co-Simulation only, not Model Exchange"),
        (2, "fmuType = 2 is not an fmi2Type"),
        (-1, "fmuType = -1 is not an fmi2Type"),
        (i32::MAX, "is not an fmi2Type"),
    ] {
        assert!(!try_with(name, fmu_type, guid.as_ptr(), null()));
        assert!(log.last().contains(why), "{}", log.last());
    }
    for (bad, why) in [
        (c"", "does not match this FMU's"),
        (c"{BallScrewEHSA}", "does not match this FMU's"),
    ] {
        assert!(!try_with(name, 1, bad.as_ptr(), null()));
        assert!(
            log.last().contains(why) && log.last().contains("GUID"),
            "{}",
            log.last()
        );
    }
    assert!(!try_with(name, 1, null(), null()));
    assert!(log.last().contains("fmuGUID is NULL"), "{}", log.last());
    assert!(!try_with(null(), 1, guid.as_ptr(), null()));
    assert!(log.last().contains("instanceName is NULL"), "{}", log.last());
    assert!(!try_with(c"".as_ptr(), 1, guid.as_ptr(), null()));
    assert!(log.last().contains("instanceName is empty"), "{}", log.last());
    for bad in [c"", c"resources", c"/abs/path", c"1file:///x", c":x"] {
        assert!(!try_with(name, 1, guid.as_ptr(), bad.as_ptr()), "{bad:?}");
        assert!(log.last().contains("is not a URI"), "{}", log.last());
    }
    for good in [c"file:///tmp/r", c"file:/C:/r", c"http://example.org/r"] {
        assert!(
            try_with(name, 1, guid.as_ptr(), good.as_ptr()),
            "{good:?}: {}",
            log.last()
        );
    }
    assert!(
        try_with(name, 1, guid.as_ptr(), null()),
        "a NULL fmuResourceLocation is fine"
    );
    // Callbacks: NULL is refused; a NULL logger works (errors go nowhere).
    assert!(unsafe { fmi2Instantiate(name, 1, guid.as_ptr(), null(), ptr::null(), 0, 0) }.is_null());
    let silent = ballscrew_ehsa::fmi::ffi::fmi2CallbackFunctions {
        logger: None,
        ..callbacks(&log)
    };
    let c = unsafe { fmi2Instantiate(name, 1, guid.as_ptr(), null(), &silent, 0, 1) };
    assert!(!c.is_null());
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, -1.0, 0) }, ERROR);
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn parameters_beyond_the_numerical_range_are_an_error_not_a_nan() {
    // Each value finite and accepted on its own; together they overflow an
    // output. The FMU says which, rather than handing out inf or NaN.
    let fmu = Fmu::instantiate("extreme");
    assert_eq!(fmu.set("A", 1e300), OK);
    assert_eq!(fmu.set("f", 1e10), OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    let all: Vec<u32> = (0..ExportedModel::variables().len() as u32).collect();
    let mut values = vec![0.0; all.len()];
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, all.as_ptr(), all.len(), values.as_mut_ptr()) },
        ERROR
    );
    assert!(fmu.log.last().contains("is not finite"), "{}", fmu.log.last());
    let fmu = Fmu::instantiate("extreme");
    assert_eq!(fmu.set("A", 1e300), OK);
    assert_eq!(fmu.set("f", 1e10), OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, ERROR);
    assert!(fmu.log.last().contains("is not finite"), "{}", fmu.log.last());
    // An input that overflows an output while stepping: refused when read.
    let fmu = Fmu::driven_to(STEPPING);
    assert_eq!(fmu.set("a_base", f64::MAX), OK);
    let status = unsafe { fmi2GetReal(fmu.c, all.as_ptr(), all.len(), values.as_mut_ptr()) };
    assert_eq!(status, ERROR);
    assert!(fmu.log.last().contains("is not finite"), "{}", fmu.log.last());
    // A step the model cannot take (a stiffness beyond its range): fmi2Error.
    let fmu = Fmu::ready(&[("k", 1e60)]);
    assert_eq!(fmu.step(0.0, 1e-3), ERROR);
    assert!(fmu.log.last().contains("fmi2DoStep"), "{}", fmu.log.last());
}

#[test]
fn an_extreme_frequency_does_not_hang_the_step() {
    let (done, wait) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let fmu = Fmu::ready(&[("f", 1e100)]);
        let status = fmu.step(0.0, 1e-3);
        done.send(status).unwrap();
    });
    let status = wait
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("fmi2DoStep returned within 10 s");
    assert_eq!(status, ERROR);
}
