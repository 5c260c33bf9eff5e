//! The exported C API, called in process: state machine, argument checks,
//! logging, FMU states, derivatives. Expected values come from the standard
//! and from closed forms, not from earlier runs.
#![allow(unsafe_code)]

mod common;

use ballscrew_ehsa::ExportedModel;
use ballscrew_ehsa::fmi::Model;
use ballscrew_ehsa::fmi::ffi::fmi2FMUstate;
use ballscrew_ehsa::fmi2::*;
use ballscrew_ehsa::physics::{Params, SineResponse};
use common::*;
use std::ptr;

#[test]
fn headline_case_through_the_api() {
    let fmu = Fmu::ready(&[]);
    fmu.run(20_000, 1e-3);
    // docs/model-notes.md: 1239.6 W over 0-20 s from rest.
    assert!((fmu.get("P_avg") - 1239.6).abs() < 0.05);
    let exact = SineResponse::new(&Params::PAPER, 490.0);
    let (z, v) = exact.state(20.0);
    // Exact integrator: 1e-10 of the amplitude (see tests/physics.rs).
    assert!((fmu.get("z") - z).abs() < 1e-10 * exact.steady_amplitude());
    assert!((fmu.get("v") - v).abs() < 1e-10 * exact.steady_amplitude() * 2.0 * std::f64::consts::PI * 6.81);
}

#[test]
fn invalid_values_are_refused_named_and_not_applied() {
    for (name, value, why) in [
        ("m", -1.0, "must be > 0"),
        ("m", 0.0, "must be > 0"),
        ("R_int", 0.0, "must be > 0"),
        ("eta_g", 1.5, "in (0, 1]"),
        ("eta_b", 0.0, "in (0, 1]"),
        ("k", f64::INFINITY, "finite"),
        ("R_load", -5.0, ">= 0"),
        ("R_load", f64::NAN, "finite"),
        ("a_base", f64::NEG_INFINITY, "finite"),
    ] {
        let fmu = Fmu::instantiate("bad");
        let before = get_all_instantiated(&fmu);
        assert_eq!(fmu.set(name, value), ERROR, "{name} = {value}");
        let message = fmu.log.last();
        assert!(
            message.contains(&format!("{name} = {value}")) && message.contains(why),
            "{message}"
        );
        // The standard's Error state: getters answer, the value is unchanged.
        assert_eq!(get_all_instantiated(&fmu), before);
        assert_eq!(fmu.set("m", 30.0), ERROR, "no set in the Error state");
        assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
        assert_eq!(fmu.set("m", 30.0), OK);
    }
}

/// All values, read through Initialization Mode's rules: GetReal is not
/// allowed in Instantiated, so read from an FMU state's copy.
fn get_all_instantiated(fmu: &Fmu) -> Vec<f64> {
    let s = fmu.state();
    let bytes = fmu.serialize(s);
    let probe = Fmu::instantiate("probe");
    let copy = probe.deserialize(&bytes).unwrap();
    let mut probe_state = copy;
    assert_eq!(unsafe { fmi2SetFMUstate(probe.c, probe_state) }, OK);
    // Instantiated forbids GetReal; move the probe to Initialization Mode
    // without touching the values.
    unsafe { fmi2EnterInitializationMode(probe.c) };
    let values = probe.get_all();
    unsafe { fmi2FreeFMUstate(probe.c, &mut probe_state) };
    let mut own = s;
    unsafe { fmi2FreeFMUstate(fmu.c, &mut own) };
    values
}

#[test]
fn a_mixed_set_applies_nothing() {
    let fmu = Fmu::ready(&[]);
    let vrs = [vr("R_load"), vr("R_load")];
    let values = [100.0, -1.0];
    assert_eq!(unsafe { fmi2SetReal(fmu.c, vrs.as_ptr(), 2, values.as_ptr()) }, ERROR);
    assert_eq!(fmu.get("R_load"), 490.0);
}

#[test]
fn causality_and_variability_rules() {
    let fmu = Fmu::ready(&[]);
    assert_eq!(fmu.set("z", 1.0), ERROR);
    assert!(fmu.log.last().contains("z (value reference") && fmu.log.last().contains("output"));
    let fmu = Fmu::ready(&[]);
    assert_eq!(fmu.set("m_eq", 1.0), ERROR);
    assert!(fmu.log.last().contains("calculatedParameter"));
    let fmu = Fmu::ready(&[]);
    assert_eq!(fmu.set("m", 30.0), ERROR, "fixed parameter after initialization");
    assert!(
        fmu.log.last().contains("before fmi2ExitInitializationMode"),
        "{}",
        fmu.log.last()
    );
    let fmu = Fmu::ready(&[]);
    assert_eq!(fmu.set("R_load", 30.0), OK, "inputs may change while stepping");
    assert_eq!(fmu.get("c_eq"), Params::PAPER.damping(30.0));
}

#[test]
fn parameters_set_in_initialization_mode_set_the_initial_state() {
    let fmu = Fmu::instantiate("init");
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(fmu.set("z0", 3e-3), OK);
    assert_eq!(fmu.set("m", 100.0), OK);
    assert_eq!(fmu.get("z"), 3e-3);
    assert_eq!(fmu.get("F_base") + 100.0 * fmu.get("a_body"), 0.0);
    let p = Params {
        m: 100.0,
        ..Params::PAPER
    };
    assert_eq!(fmu.get("m_eq"), p.equivalent_mass());
}

#[test]
fn illegal_call_sequences() {
    let fmu = Fmu::instantiate("seq");
    assert_eq!(fmu.step(0.0, 1e-3), ERROR);
    assert!(
        fmu.log.last().contains("fmi2DoStep: Illegal call sequence"),
        "{}",
        fmu.log.last()
    );
    let fmu = Fmu::instantiate("seq");
    let mut x = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, &vr("z"), 1, &mut x) },
        ERROR,
        "no GetReal in Instantiated"
    );
    let fmu = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2CancelStep(fmu.c) }, ERROR, "no step is in progress");
    assert!(fmu.log.last().contains("fmi2CancelStep: Illegal call sequence"));
    let fmu = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, ERROR);
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    assert_eq!(fmu.step(0.01, 1e-3), ERROR, "no DoStep after Terminate");
    // Still readable after an error, and Reset starts over.
    assert!(fmu.get("E_load") > 0.0);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, OK);
    assert_eq!(fmu.get("E_load"), 0.0);
    assert_eq!(fmu.get("z"), 0.0);
}

#[test]
fn do_step_arguments() {
    for (t, h, why) in [
        (0.0, 0.0, "must be finite and > 0"),
        (0.0, -1e-3, "must be finite and > 0"),
        (0.0, f64::NAN, "must be finite and > 0"),
        (0.0, f64::INFINITY, "must be finite and > 0"),
        (0.5, 1e-3, "is not the FMU's time 0"),
        (f64::NAN, 1e-3, "is not the FMU's time"),
    ] {
        let fmu = Fmu::ready(&[]);
        assert_eq!(fmu.step(t, h), ERROR, "t = {t}, h = {h}");
        assert!(fmu.log.last().contains(why), "{}", fmu.log.last());
        assert_eq!(fmu.get("E_load"), 0.0, "a refused step changes nothing");
    }
    // Rounding of t_next - t is accepted; the FMU follows the importer's time.
    let fmu = Fmu::ready(&[]);
    assert_eq!(fmu.step(0.0, 0.1), OK);
    assert_eq!(fmu.step(0.1 + 1e-16, 0.1), OK);
    // A step past stopTime is refused.
    let fmu = Fmu::instantiate("stop");
    unsafe {
        fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 1.0);
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
    }
    assert_eq!(fmu.step(0.0, 1.0), OK);
    assert_eq!(fmu.step(1.0, 0.5), ERROR);
    assert!(fmu.log.last().contains("stopTime"));
}

#[test]
fn null_and_unknown_arguments() {
    let fmu = Fmu::ready(&[]);
    let mut x = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(fmu.c, null(), 0, ptr::null_mut()) },
        OK,
        "nvr = 0 needs no arrays"
    );
    assert_eq!(unsafe { fmi2GetReal(fmu.c, null(), 1, &mut x) }, ERROR);
    assert!(fmu.log.last().contains("vr[] is NULL"));
    let fmu = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &0, 1, ptr::null_mut()) }, ERROR);
    let fmu = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &999, 1, &mut x) }, ERROR);
    assert!(fmu.log.last().contains("unknown value reference 999"));
    let fmu = Fmu::ready(&[]);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &0, 1, &mut i) }, ERROR);
    assert!(
        fmu.log
            .last()
            .contains("m (value reference 0) is a Real, not an Integer")
    );
    let fmu = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &0, 1, &1) }, ERROR);
    // A NULL instance is refused, never dereferenced.
    assert_eq!(unsafe { fmi2DoStep(ptr::null_mut(), 0.0, 1e-3, 0) }, ERROR);
    assert_eq!(unsafe { fmi2GetReal(ptr::null_mut(), &0, 1, &mut x) }, ERROR);
    unsafe { fmi2FreeInstance(ptr::null_mut()) };
}

#[test]
fn instantiate_checks() {
    let log = Log::default();
    let functions = callbacks(&log);
    let name = c("i");
    let try_with = |fmu_type: i32, guid: &str, resources: Option<&str>| {
        let guid = c(guid);
        let resources = resources.map(c);
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &functions,
                0,
                0,
            )
        };
        let made = !c.is_null();
        unsafe { fmi2FreeInstance(c) };
        made
    };
    let good_guid = fmu_framework::xml::guid::<ExportedModel>().unwrap();
    let good = good_guid.as_str();
    assert!(try_with(1, good, None), "a NULL resource location is fine");
    assert!(try_with(1, good, Some("file:///tmp/resources")));
    assert!(!try_with(1, "{00000000-0000-0000-0000-000000000000}", None));
    assert!(log.last().contains("GUID"));
    assert!(try_with(0, good, None), "Model Exchange too: {}", log.last());
    assert!(!try_with(7, good, None));
    assert!(log.last().contains("fmuType = 7 is not an fmi2Type"));
    assert!(!try_with(1, good, Some("/not/a/uri")));
    assert!(log.last().contains("not a URI"));
    assert!(unsafe { fmi2Instantiate(name.as_ptr(), 1, c(good).as_ptr(), null(), ptr::null(), 0, 0) }.is_null());
}

#[test]
fn logger_gets_environment_and_a_copied_name() {
    let log = Box::new(Log::default());
    let functions = callbacks(&log);
    let mut name = c("original").into_bytes_with_nul();
    let component = unsafe { fmi2Instantiate(name.as_ptr().cast(), 1, guid().as_ptr(), null(), &functions, 0, 1) };
    assert!(!component.is_null());
    name.fill(b'x');
    *name.last_mut().unwrap() = 0;
    let category = c("100%s%n");
    let categories = [category.as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(component, 1, 1, categories.as_ptr()) },
        ERROR
    );
    let entries = log.entries.borrow();
    let (who, status, cat, message) = entries.last().unwrap();
    assert_eq!(who, "original");
    assert_eq!(*status, ERROR);
    assert_eq!(cat, "logStatusError");
    assert!(message.contains("100%s%n"), "{message}");
    drop(entries);
    unsafe { fmi2FreeInstance(component) };
}

#[test]
fn debug_logging_categories() {
    let fmu = Fmu::ready(&[]);
    let calls = c("logCalls");
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, 1, 1, [calls.as_ptr()].as_ptr()) },
        OK
    );
    fmu.run(1, 1e-3);
    assert!(fmu.log.last().contains("fmi2DoStep: currentCommunicationPoint = 0"));
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, 0, 0, null()) }, OK);
    fmu.log.clear();
    fmu.run(1, 1e-3);
    assert!(fmu.log.messages().is_empty());
}

#[test]
fn fmu_state_round_trips_resume_bit_identically() {
    // The same sequence of step sizes (with their rounding) in every run.
    let reference = Fmu::ready(&[("R_load", 120.0)]);
    reference.run(1000, 1e-3);
    reference.run(2000, 1e-3);
    let fmu = Fmu::ready(&[("R_load", 120.0)]);
    fmu.run(1000, 1e-3);
    let saved = fmu.state();
    let bytes = fmu.serialize(saved);
    fmu.run(2000, 1e-3);
    assert_eq!(fmu.get_all(), reference.get_all());
    // Back to t = 1 and on again: identical to the bit.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    fmu.run(2000, 1e-3);
    assert_eq!(fmu.get_all(), reference.get_all());
    // The serialized state, in another instance.
    let other = Fmu::instantiate("other");
    let restored = other.deserialize(&bytes).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, OK);
    other.run(2000, 1e-3);
    assert_eq!(other.get_all(), reference.get_all());
    // Updating a state in place, and freeing.
    let mut s = saved;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, OK);
    assert_eq!(s, saved, "a non-NULL state is updated in place");
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, OK);
    assert!(s.is_null());
    let mut nothing: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut nothing) }, OK);
}

#[test]
fn set_fmu_state_recovers_from_an_error() {
    let fmu = Fmu::ready(&[]);
    fmu.run(100, 1e-3);
    let saved = fmu.state();
    let before = fmu.get_all();
    let t = fmu.time();
    assert_eq!(fmu.set("R_load", -1.0), ERROR);
    assert_eq!(fmu.step(t, 1e-3), ERROR, "Error state");
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, OK);
    assert_eq!(fmu.get_all(), before);
    assert_eq!(fmu.step(t, 1e-3), OK);
}

#[test]
fn foreign_and_corrupt_states_are_refused() {
    let a = Fmu::ready(&[]);
    let b = Fmu::ready(&[]);
    let state_of_a = a.state();
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, state_of_a) }, ERROR);
    assert!(b.log.last().contains("not an FMU state of this instance"));
    let mut fake = 0u64;
    let c = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2SetFMUstate(c.c, (&mut fake as *mut u64).cast()) }, ERROR);
    let bytes = a.serialize(state_of_a);
    let d = Fmu::ready(&[]);
    assert_eq!(d.deserialize(&bytes[..bytes.len() - 1]), Err(ERROR));
    let mut longer = bytes.clone();
    longer.push(0);
    let e = Fmu::ready(&[]);
    assert_eq!(e.deserialize(&longer), Err(ERROR));
    let f = Fmu::ready(&[]);
    assert_eq!(f.deserialize(b"garbage"), Err(ERROR));
    // A byte flipped anywhere either fails to decode or decodes to a valid
    // state: never a crash, never a NaN or negative mass inside.
    for i in 0..bytes.len() {
        let mut flipped = bytes.clone();
        flipped[i] ^= 0x5a;
        let g = Fmu::ready(&[]);
        if let Ok(s) = g.deserialize(&flipped) {
            assert_eq!(unsafe { fmi2SetFMUstate(g.c, s) }, OK);
        }
    }
}

#[test]
fn two_instances_do_not_interfere() {
    // The same step sequence (with its rounding) alone and interleaved.
    let solo_a = Fmu::ready(&[("m", 24.0)]);
    let solo_b = Fmu::ready(&[("m", 200.0), ("k", 10795.0), ("f", 1.12)]);
    for i in 0..500 {
        assert_eq!(solo_a.step(i as f64 * 1e-3, 1e-3), OK);
    }
    for i in 0..500 {
        assert_eq!(solo_b.step(i as f64 * 2e-3, 2e-3), OK);
    }
    let a = Fmu::ready(&[("m", 24.0)]);
    let b = Fmu::ready(&[("m", 200.0), ("k", 10795.0), ("f", 1.12)]);
    for i in 0..500 {
        assert_eq!(a.step(i as f64 * 1e-3, 1e-3), OK);
        assert_eq!(b.step(i as f64 * 2e-3, 2e-3), OK);
    }
    assert_eq!(a.get_all(), solo_a.get_all());
    assert_eq!(b.get_all(), solo_b.get_all());
}

#[test]
fn directional_derivatives_are_exact() {
    let fmu = Fmu::ready(&[]);
    fmu.run(123, 1e-3);
    let p = Params::PAPER;
    let (m, m_add, m_eq) = (p.m, p.added_mass(), p.equivalent_mass());
    let unknowns = [vr("a"), vr("F_base"), vr("a_body"), vr("x_body"), vr("z")];
    let knowns = [vr("a_base")];
    let mut out = [0.0; 5];
    let status = unsafe {
        fmi2GetDirectionalDerivative(fmu.c, unknowns.as_ptr(), 5, knowns.as_ptr(), 1, &1.0, out.as_mut_ptr())
    };
    assert_eq!(status, OK);
    // From Eq. 6 and F_base = -m a_body, by hand.
    let expected = [-m / m_eq, -m * m_add / m_eq, 1.0 - m / m_eq, 0.0, 0.0];
    for (o, e) in out.iter().zip(expected) {
        // A few roundings of the same formulas.
        assert!((o - e).abs() < 1e-14 * e.abs().max(1.0), "{out:?} vs {expected:?}");
    }
    // d c_eq / d R_load = -c_eq / (R_int + R_load).
    let mut dc = 0.0;
    unsafe { fmi2GetDirectionalDerivative(fmu.c, &vr("c_eq"), 1, &vr("R_load"), 1, &1.0, &mut dc) };
    let r = p.r_int + 490.0;
    assert!((dc + p.damping(490.0) / r).abs() < 1e-14);
    // Parameters are knowns only in Initialization Mode.
    assert_eq!(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &vr("z"), 1, &vr("m"), 1, &1.0, &mut dc) },
        ERROR
    );
}

#[test]
fn directional_derivatives_in_initialization_mode() {
    let fmu = Fmu::instantiate("dd");
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    let mut d = [0.0; 2];
    let unknowns = [vr("m_eq"), vr("z")];
    let knowns = [vr("m"), vr("z0")];
    let seeds = [1.0, 2.0];
    let status = unsafe {
        fmi2GetDirectionalDerivative(
            fmu.c,
            unknowns.as_ptr(),
            2,
            knowns.as_ptr(),
            2,
            seeds.as_ptr(),
            d.as_mut_ptr(),
        )
    };
    assert_eq!(status, OK);
    assert_eq!(d, [1.0, 2.0]);
}

#[test]
fn model_structure_dependencies_match_the_jacobian() {
    // A declared dependency on an input is there iff the exact partial
    // derivative is non-zero at a generic point.
    let fmu = Fmu::ready(&[("z0", 1e-3), ("v0", 0.2)]);
    fmu.run(77, 1e-3);
    let table = ExportedModel::variables();
    let inputs: Vec<u32> = (0..table.len() as u32)
        .filter(|&i| table[i as usize].causality == ballscrew_ehsa::fmi::Causality::Input)
        .collect();
    for (i, var) in table.iter().enumerate() {
        // Partial derivatives are of Reals (mode is an Integer). The
        // extensions' rates and exit guards are constant without them: their
        // dependencies are those of the extended regimes, which the
        // conformance suite's Jacobian check covers in each configuration.
        let extension_rate = matches!(
            var.tag,
            ballscrew_ehsa::Slot::Power(_) | ballscrew_ehsa::Slot::CoilRate | ballscrew_ehsa::Slot::Guard(_)
        );
        if var.causality != ballscrew_ehsa::fmi::Causality::Output
            || var.ty() != ballscrew_ehsa::fmi::Type::Real
            || extension_rate
        {
            continue;
        }
        for &input in &inputs {
            let mut d = 0.0;
            let status = unsafe { fmi2GetDirectionalDerivative(fmu.c, &(i as u32), 1, &input, 1, &1.0, &mut d) };
            assert_eq!(status, OK);
            let declared = var.depends_on.contains(&table[input as usize].name);
            assert_eq!(
                d != 0.0,
                declared,
                "{} on {}: {d}",
                var.name,
                table[input as usize].name
            );
        }
    }
}

#[test]
fn output_derivatives() {
    let fmu = Fmu::ready(&[("R_load", 50.0)]);
    fmu.run(345, 1e-3);
    let pairs = [
        ("z", "v"),
        ("v", "a"),
        ("E_load", "P_load"),
        ("E_int", "P_int"),
        ("x_body", "v_body"),
    ];
    for (of, equals) in pairs {
        let mut d = 0.0;
        assert_eq!(
            unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr(of), 1, &1, &mut d) },
            OK
        );
        assert_eq!(d, fmu.get(equals), "d {of}/dt");
    }
    // d P_load/dt against a central difference over +-1 us of exact steps:
    // the difference quotient is good to (w dt)^2 ~ 1e-9 relative.
    let mut rate = 0.0;
    unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("P_load"), 1, &1, &mut rate) };
    let at = fmu.state();
    let t = fmu.time();
    let dt = 1e-6;
    let before = Fmu::ready(&[("R_load", 50.0)]);
    before.run(345, 1e-3);
    assert_eq!(before.step(before.time(), dt), OK);
    let plus = before.get("P_load");
    let minus_fmu = Fmu::ready(&[("R_load", 50.0)]);
    minus_fmu.run(344, 1e-3);
    let t_minus = minus_fmu.time();
    assert_eq!(minus_fmu.step(t_minus, t - dt - t_minus), OK);
    let minus = minus_fmu.get("P_load");
    let fd = (plus - minus) / (2.0 * dt);
    assert!((fd - rate).abs() < 1e-6 * rate.abs().max(1.0), "{fd} vs {rate}");
    let mut s = at;
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
    // Orders beyond maxOutputDerivativeOrder and non-outputs are refused.
    let fmu = Fmu::ready(&[]);
    let mut d = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("z"), 1, &2, &mut d) },
        ERROR
    );
    let fmu = Fmu::ready(&[]);
    assert_eq!(
        unsafe { fmi2GetRealOutputDerivatives(fmu.c, &vr("m"), 1, &1, &mut d) },
        ERROR
    );
}

#[test]
fn input_derivatives() {
    let fmu = Fmu::ready(&[("A", 0.0)]);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("a_base"), 1, &1, &3.0) },
        OK
    );
    assert_eq!(fmu.step(0.0, 0.1), OK);
    // Held derivatives extrapolate the input over the step, then clear.
    assert!((fmu.get("a_base") - 0.3).abs() < 1e-15);
    let fmu = Fmu::ready(&[]);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("R_load"), 1, &1, &0.0) },
        OK
    );
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("R_load"), 1, &1, &2.0) },
        ERROR
    );
    assert!(fmu.log.last().contains("R_load is held constant"));
    let fmu = Fmu::ready(&[]);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("a_base"), 1, &3, &1.0) },
        ERROR
    );
    let fmu = Fmu::ready(&[]);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &vr("z"), 1, &1, &1.0) },
        ERROR
    );
}

#[test]
fn statuses() {
    let fmu = Fmu::ready(&[]);
    fmu.run(10, 1e-3);
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, 2, &mut t) }, OK);
    assert!((t - 0.01).abs() < 1e-15);
    let mut b = 7;
    assert_eq!(unsafe { fmi2GetBooleanStatus(fmu.c, 3, &mut b) }, OK);
    assert_eq!(b, 0);
    let mut s = 7;
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, 0, &mut s) }, OK);
    assert_eq!(s, OK);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetIntegerStatus(fmu.c, 0, &mut i) }, ERROR);
    let fmu = Fmu::ready(&[]);
    let mut text = ptr::null();
    assert_eq!(unsafe { fmi2GetStringStatus(fmu.c, 1, &mut text) }, ERROR);
    let fmu = Fmu::ready(&[]);
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, 99, &mut t) }, ERROR);
}

#[test]
fn version_and_platform() {
    let text = |p| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap().to_owned();
    assert_eq!(text(unsafe { fmi2GetVersion() }), "2.0");
    assert_eq!(text(unsafe { fmi2GetTypesPlatform() }), "default");
}
