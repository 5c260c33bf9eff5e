//! Every exported fmi2* function in every state this FMU can reach, against
//! the FMI 2.0 Co-Simulation state table. Allowed calls (with arguments that
//! meet the table's conditions) work; forbidden ones return fmi2Error with an
//! "Illegal call sequence" log message, move the instance to the Error state
//! and change none of its values.
//!
//! The table is data, copied from the standard, not from our code (the test
//! never asks `Call::allowed_in`).
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::fmi::State;
use ballscrew_ehsa::fmi::ffi::exports::*;
use ballscrew_ehsa::fmi::ffi::{fmi2FMUstate, fmi2Status, fmi2String};
use common::*;
use std::collections::BTreeSet;
use std::ptr;

/// FMI 2.0.5, section 4.2.4 "State Machine of Calling Sequence from Master
/// to Slave", the table after the state diagram (modelica/fmi-standard, tag
/// v2.0.5, docs/4_2_co-simulation_api.adoc), row by row. Columns:
///
///   start/end, instantiated, Initialization Mode, stepComplete,
///   stepInProgress, stepFailed, stepCanceled, terminated, error, fatal
///
/// `x`: allowed; `.`: not allowed; a digit: allowed if the standard's
/// condition holds:
///   1 a variable with variability != "constant" that has initial = "exact"
///     or "approx" (here: the parameters; inputs have no `initial`)
///   2 a variable with causality = "output" or listed under InitialUnknowns
///   3 a variable with variability != "constant" that has initial = "exact",
///     or causality = "input"
///   6 a variable with causality = "input", or causality = "parameter" and
///     variability = "tunable"
///   7 always, but retrieved values are usable for debugging only
///   8 always, but if status is other than fmi2Terminated, retrieved values
///     are usable for debugging only
const TABLE: &[(&str, &str)] = &[
    ("fmi2GetTypesPlatform", "x x x x x x x x x ."),
    ("fmi2GetVersion", "x x x x x x x x x ."),
    ("fmi2SetDebugLogging", ". x x x x x x x x ."),
    ("fmi2Instantiate", "x . . . . . . . . ."),
    ("fmi2FreeInstance", ". x x x . x x x x ."),
    ("fmi2SetupExperiment", ". x . . . . . . . ."),
    ("fmi2EnterInitializationMode", ". x . . . . . . . ."),
    ("fmi2ExitInitializationMode", ". . x . . . . . . ."),
    ("fmi2Terminate", ". . . x . x . . . ."),
    ("fmi2Reset", ". x x x . x x x x ."),
    ("fmi2GetReal", ". . 2 x . 8 7 x 7 ."),
    ("fmi2GetInteger", ". . 2 x . 8 7 x 7 ."),
    ("fmi2GetBoolean", ". . 2 x . 8 7 x 7 ."),
    ("fmi2GetString", ". . 2 x . 8 7 x 7 ."),
    ("fmi2SetReal", ". 1 3 6 . . . . . ."),
    ("fmi2SetInteger", ". 1 3 6 . . . . . ."),
    ("fmi2SetBoolean", ". 1 3 6 . . . . . ."),
    ("fmi2SetString", ". 1 3 6 . . . . . ."),
    ("fmi2GetFMUstate", ". x x x . 8 7 x 7 ."),
    ("fmi2SetFMUstate", ". x x x . x x x x ."),
    ("fmi2FreeFMUstate", ". x x x . x x x x ."),
    ("fmi2SerializedFMUstateSize", ". x x x . x x x x ."),
    ("fmi2SerializeFMUstate", ". x x x . x x x x ."),
    ("fmi2DeSerializeFMUstate", ". x x x . x x x x ."),
    ("fmi2GetDirectionalDerivative", ". . x x . 8 7 x 7 ."),
    ("fmi2SetRealInputDerivatives", ". x x x . . . . . ."),
    ("fmi2GetRealOutputDerivatives", ". . . x . 8 x x 7 ."),
    ("fmi2DoStep", ". . . x . . . . . ."),
    ("fmi2CancelStep", ". . . . x . . . . ."),
    ("fmi2GetStatus", ". . . x x x . x . ."),
    ("fmi2GetRealStatus", ". . . x x x . x . ."),
    ("fmi2GetIntegerStatus", ". . . x x x . x . ."),
    ("fmi2GetBooleanStatus", ". . . x x x . x . ."),
    ("fmi2GetStringStatus", ". . . x x x . x . ."),
];

/// The table's column of each state this FMU reaches. stepInProgress (4) and
/// stepCanceled (6) need an fmi2DoStep that returned fmi2Pending, stepFailed
/// (5) one that returned fmi2Discard, fatal (9) an fmi2Fatal: this FMU never
/// returns any of them (see `no_call_returns_discard_pending_or_fatal`).
fn column(state: Reached) -> usize {
    match state {
        Reached::Instantiated => 1,
        Reached::InitializationMode => 2,
        Reached::StepComplete => 3,
        Reached::Terminated => 7,
        Reached::Error => 8,
    }
}

fn allowed(function: &str, state: Reached) -> bool {
    let (_, row) = TABLE
        .iter()
        .find(|(name, _)| *name == function)
        .unwrap_or_else(|| panic!("{function} is not in the table"));
    let cells: Vec<&str> = row.split(' ').collect();
    assert_eq!(cells.len(), 10, "{function}: ten columns");
    cells[column(state)] != "."
}

/// What an allowed call answers. The standard allows fmi2GetIntegerStatus
/// and fmi2GetStringStatus in these states, but FMI 2.0 defines no Integer
/// status at all and the String one (fmi2PendingStatus) only for a pending
/// step: refused for that reason, not for the state.
fn refused_even_when_allowed(function: &str) -> Option<&'static str> {
    match function {
        "fmi2GetIntegerStatus" => Some("is not a status of type fmi2Integer"),
        "fmi2GetStringStatus" => Some("no asynchronous step is pending"),
        _ => None,
    }
}

/// Calls `function` on `fmu` with arguments that meet the table's condition
/// for the state (numbered cells), so that only the state can refuse it.
fn call(function: &str, fmu: &Fmu, state: Reached) -> fmi2Status {
    let c = fmu.c;
    // The FMU's time, as `Fmu::driven_to` stepped (10 steps of 1 ms once
    // initialized); asking the FMU would be a call of its own.
    let t = match state {
        Reached::Instantiated | Reached::InitializationMode => 0.0,
        _ => 10.0 * 1e-3,
    };
    unsafe {
        match function {
            "fmi2SetDebugLogging" => {
                let calls = c"logCalls";
                fmi2SetDebugLogging(c, 0, 1, [calls.as_ptr()].as_ptr())
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, 30.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            // 2: an output.
            "fmi2GetReal" => {
                let mut x = 0.0;
                fmi2GetReal(c, &vr("z"), 1, &mut x)
            }
            // No Integer, Boolean or String variables: empty arrays.
            "fmi2GetInteger" => fmi2GetInteger(c, null(), 0, ptr::null_mut()),
            "fmi2GetBoolean" => fmi2GetBoolean(c, null(), 0, ptr::null_mut()),
            "fmi2GetString" => fmi2GetString(c, null(), 0, ptr::null_mut()),
            // 1 and 3: a parameter before initialization; 6: an input after.
            "fmi2SetReal" => match state {
                Reached::Instantiated | Reached::InitializationMode => fmi2SetReal(c, &vr("m"), 1, &30.0),
                _ => fmi2SetReal(c, &vr("R_load"), 1, &200.0),
            },
            "fmi2SetInteger" => fmi2SetInteger(c, null(), 0, null()),
            "fmi2SetBoolean" => fmi2SetBoolean(c, null(), 0, null()),
            "fmi2SetString" => fmi2SetString(c, null(), 0, null()),
            "fmi2GetFMUstate" => {
                let mut s: fmi2FMUstate = ptr::null_mut();
                fmi2GetFMUstate(c, &mut s)
            }
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, own_state(fmu)),
            "fmi2FreeFMUstate" => {
                let mut s = own_state(fmu);
                fmi2FreeFMUstate(c, &mut s)
            }
            "fmi2SerializedFMUstateSize" => {
                let mut size = 0;
                fmi2SerializedFMUstateSize(c, own_state(fmu), &mut size)
            }
            "fmi2SerializeFMUstate" => {
                let s = own_state(fmu);
                let bytes = fmu.serialize(s);
                let mut out = vec![0u8; bytes.len()];
                fmi2SerializeFMUstate(c, s, out.as_mut_ptr().cast(), out.len())
            }
            "fmi2DeSerializeFMUstate" => {
                let bytes = fmu.serialize(own_state(fmu));
                let mut s: fmi2FMUstate = ptr::null_mut();
                fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut s)
            }
            "fmi2GetDirectionalDerivative" => {
                let mut d = 0.0;
                fmi2GetDirectionalDerivative(c, &vr("a"), 1, &vr("a_base"), 1, &1.0, &mut d)
            }
            "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(c, &vr("a_base"), 1, &1, &0.5),
            "fmi2GetRealOutputDerivatives" => {
                let mut d = 0.0;
                fmi2GetRealOutputDerivatives(c, &vr("z"), 1, &1, &mut d)
            }
            "fmi2DoStep" => fmi2DoStep(c, t, 1e-3, 0),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => {
                let mut s = -1;
                fmi2GetStatus(c, 0, &mut s) // fmi2DoStepStatus
            }
            "fmi2GetRealStatus" => {
                let mut x = f64::NAN;
                fmi2GetRealStatus(c, 2, &mut x) // fmi2LastSuccessfulTime
            }
            "fmi2GetIntegerStatus" => {
                let mut i = -1;
                fmi2GetIntegerStatus(c, 0, &mut i)
            }
            "fmi2GetBooleanStatus" => {
                let mut b = -1;
                fmi2GetBooleanStatus(c, 3, &mut b) // fmi2Terminated
            }
            "fmi2GetStringStatus" => {
                let mut s: fmi2String = ptr::null();
                fmi2GetStringStatus(c, 1, &mut s) // fmi2PendingStatus
            }
            other => panic!("no call for {other}"),
        }
    }
}

/// An FMU state of this instance, taken now (fmi2GetFMUstate is allowed in
/// every state this FMU reaches); fmi2FreeInstance frees it.
fn own_state(fmu: &Fmu) -> fmi2FMUstate {
    fmu.state()
}

/// The functions that take an instance, from the exported symbols: the test
/// covers each exactly once.
fn exported_functions() -> BTreeSet<String> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/fmi/ffi/exports.rs");
    let source = std::fs::read_to_string(path).expect("exports.rs");
    source
        .split("extern \"C\" fn ")
        .skip(1)
        .map(|rest| rest.split('(').next().unwrap().trim().to_owned())
        .collect()
}

#[test]
fn the_table_lists_every_exported_function() {
    let exported = exported_functions();
    let listed: BTreeSet<String> = TABLE.iter().map(|(name, _)| name.to_string()).collect();
    assert_eq!(exported, listed);
    assert_eq!(exported.len(), 34);
}

#[test]
fn every_call_in_every_reachable_state() {
    let mut checked = 0;
    for &(function, _) in TABLE {
        if matches!(
            function,
            "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance"
        ) {
            continue; // no instance: below
        }
        for state in Reached::ALL {
            let fmu = Fmu::driven_to(state);
            let before = fmu.values();
            let status = call(function, &fmu, state);
            let log = fmu.log.messages();
            let errors: Vec<String> = fmu
                .log
                .entries
                .borrow()
                .iter()
                .filter(|e| e.1 == ERROR)
                .map(|e| e.3.clone())
                .collect();
            let illegal = format!("{function}: Illegal call sequence");
            if allowed(function, state) {
                match refused_even_when_allowed(function) {
                    None => {
                        assert_eq!(status, OK, "{function} in {state:?} is allowed: {log:?}");
                        assert!(errors.is_empty(), "{function} in {state:?}: {errors:?}");
                    }
                    Some(why) => {
                        assert_eq!(status, ERROR, "{function} in {state:?}");
                        assert!(
                            errors.iter().any(|m| m.contains(why)) && !errors.iter().any(|m| m.contains(&illegal)),
                            "{function} in {state:?}: {errors:?}"
                        );
                    }
                }
            } else {
                assert_eq!(status, ERROR, "{function} in {state:?} is not allowed");
                assert!(
                    errors.iter().any(|m| m.starts_with(&illegal)),
                    "{function} in {state:?} must log \"{illegal}\": {log:?}"
                );
                assert_eq!(
                    fmu.values(),
                    before,
                    "{function} in {state:?} was refused but changed values"
                );
                assert_eq!(
                    fmu.fmi_state_byte(),
                    State::Error as u8,
                    "{function} in {state:?}: Error state"
                );
                // Getters answer in the Error state: every value as before.
                let probe = Fmu::driven_to(state);
                if state != Reached::Instantiated {
                    assert_eq!(fmu.get_all(), probe.get_all(), "{function} in {state:?}");
                }
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 30 * Reached::ALL.len());
}

#[test]
fn calls_without_an_instance() {
    // fmi2GetTypesPlatform and fmi2GetVersion: every state, and no instance.
    let text = |p| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap().to_owned();
    for state in Reached::ALL {
        let _fmu = Fmu::driven_to(state);
        assert_eq!(text(fmi2GetTypesPlatform()), "default");
        assert_eq!(text(fmi2GetVersion()), "2.0");
    }
    // fmi2Instantiate from start/end (and while other instances live).
    let others: Vec<Fmu> = Reached::ALL.iter().map(|&s| Fmu::driven_to(s)).collect();
    let fresh = Fmu::instantiate("fresh");
    assert_eq!(fresh.values(), Fmu::instantiate("another").values());
    drop(others);
}

#[test]
fn free_instance_in_every_reachable_state() {
    for state in Reached::ALL {
        assert!(allowed("fmi2FreeInstance", state));
        let fmu = Fmu::driven_to(state);
        // With FMU states still held: fmi2FreeInstance frees them too (the
        // leak check in examples/leak_cycles.rs runs this under valgrind).
        let _held = [fmu.state(), fmu.state()];
        drop(fmu); // fmi2FreeInstance
    }
}

#[test]
fn an_error_leads_to_the_error_state_from_every_state() {
    // The standard: after fmi2Error only the error column's calls. A refused
    // argument (not a refused state) also lands there, from each state.
    for state in Reached::ALL {
        let fmu = Fmu::driven_to(state);
        let mut x = 0.0;
        assert_eq!(unsafe { fmi2GetReal(fmu.c, &999, 1, &mut x) }, ERROR);
        assert_eq!(fmu.fmi_state_byte(), State::Error as u8, "{state:?}");
        // Reset leads back to instantiated from there.
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
        assert_eq!(fmu.fmi_state_byte(), State::Instantiated as u8);
    }
}

#[test]
fn no_call_returns_discard_pending_or_fatal() {
    // stepFailed, stepInProgress, stepCanceled and fatal need fmi2DoStep to
    // return fmi2Discard, fmi2Pending or fmi2Fatal. It returns fmi2OK or
    // fmi2Error, whatever the step, including steps the model cannot take.
    for (t, h) in [
        (0.0, 1e-3),
        (0.0, 20.0),
        (0.0, 0.0),
        (1.0, 1e-3),
        (0.0, f64::NAN),
        (0.0, 1e300),
    ] {
        let fmu = Fmu::driven_to(Reached::StepComplete);
        let status = fmu.step(fmu.time() + t, h);
        assert!(status == OK || status == ERROR, "{status}");
    }
    // fmi2DoStepStatus after a step: fmi2OK, never fmi2Pending.
    let fmu = Fmu::driven_to(Reached::StepComplete);
    let mut s = -1;
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, 0, &mut s) }, OK);
    assert_eq!(s, OK);
    // fmi2CancelStep is allowed only in stepInProgress: refused everywhere.
    for state in Reached::ALL {
        let fmu = Fmu::driven_to(state);
        assert_eq!(unsafe { fmi2CancelStep(fmu.c) }, ERROR);
    }
}

#[test]
fn unreachable_states_cannot_be_smuggled_in_by_a_serialized_state() {
    // A serialized FMU state carries its FMI state: one that claims a state
    // this FMU never enters is corrupt and refused.
    let fmu = Fmu::driven_to(Reached::StepComplete);
    let s = fmu.state();
    let bytes = fmu.serialize(s);
    let guid = fmi_state_offset(&bytes);
    assert_eq!(bytes[guid], State::StepComplete as u8);
    for (state, accepted) in [
        (State::Instantiated, true),
        (State::InitializationMode, true),
        (State::StepComplete, true),
        (State::StepInProgress, false),
        (State::StepFailed, false),
        (State::StepCanceled, false),
        (State::Terminated, true),
        (State::Error, true),
        (State::Fatal, false),
    ] {
        let mut edited = bytes.clone();
        edited[guid] = state as u8;
        let probe = Fmu::driven_to(Reached::StepComplete);
        let result = probe.deserialize(&edited);
        assert_eq!(result.is_ok(), accepted, "{state:?}: {:?}", probe.log.messages());
        if let Ok(restored) = result {
            assert_eq!(unsafe { fmi2SetFMUstate(probe.c, restored) }, OK);
            assert_eq!(probe.fmi_state_byte(), state as u8);
        } else {
            assert!(probe.log.last().contains("is in state"), "{}", probe.log.last());
        }
    }
}

#[test]
fn setters_outside_the_conditions_are_refused_and_change_nothing() {
    // The numbered cells' conditions: what does not meet them is refused
    // with the variable named, and nothing changes.
    // (Inputs are accepted in instantiated too, where condition 1 strictly
    // does not cover them: harmless leniency, and what masters such as fmpy
    // do with start values.)
    let cases: [(Reached, &str, f64, &str); 5] = [
        (Reached::Instantiated, "z", 1.0, "cannot be set"),
        (Reached::Instantiated, "m_eq", 1.0, "calculatedParameter"),
        (Reached::InitializationMode, "F_base", 1.0, "cannot be set"),
        (Reached::StepComplete, "m", 30.0, "before fmi2ExitInitializationMode"),
        (Reached::StepComplete, "z", 1.0, "cannot be set"),
    ];
    for (state, name, value, why) in cases {
        let fmu = Fmu::driven_to(state);
        let before = fmu.values();
        assert_eq!(fmu.set(name, value), ERROR, "{name} in {state:?}");
        assert!(
            fmu.log.last().contains(name) && fmu.log.last().contains(why),
            "{name} in {state:?}: {}",
            fmu.log.last()
        );
        assert_eq!(fmu.values(), before);
    }
}
