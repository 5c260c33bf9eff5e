//! Every argument of the C API that can be wrong, on a fresh instance each:
//! the call returns fmi2Error, logs a message that names the problem, does
//! not crash and changes none of the instance's values (compared through its
//! serialized FMU state, which holds every parameter, input, derivative and
//! the internal state). And the capabilities the modelDescription claims
//! are the ones the calls have.
//!
//! The variables come from [`Roles`]. A call that needs a capability the
//! model lacks (input or output derivatives, directional derivatives) is
//! refused for that first, with the capability named: where a case's
//! message depends on one, `needs` gives the message expected of the model.

use crate::importer::{ERROR, Log, OK, c, callbacks, fmi_state_offset, guid, null};
use crate::{Fmu, Reached, Roles, Target};
use fmu_framework::ffi::{fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2String};
use fmu_framework::{Causality, Model, Type, Validity, Variability, capabilities};
use std::ptr;

type Call<T> = Box<dyn Fn(&Fmu<T>) -> fmi2Status>;

/// A refused call: where it is made, what it is, what the log must say.
struct Case<T: Target> {
    state: Reached,
    what: String,
    call: Call<T>,
    says: Vec<String>,
}

fn case<T: Target>(
    state: Reached,
    what: impl Into<String>,
    says: &[&str],
    call: impl Fn(&Fmu<T>) -> fmi2Status + 'static,
) -> Case<T> {
    Case {
        state,
        what: what.into(),
        call: Box::new(call),
        says: says.iter().map(|s| s.to_string()).collect(),
    }
}

/// Runs each case on a fresh instance: fmi2Error, the message, no change.
fn check<T: Target>(cases: Vec<Case<T>>) {
    for Case {
        state,
        what,
        call,
        says,
    } in cases
    {
        let fmu = Fmu::<T>::driven_to(state);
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
        assert_eq!(unsafe { (fmu.api().fmi2Reset)(fmu.c) }, OK);
    }
}

const STEPPING: Reached = Reached::StepComplete;

/// The refusals of a model without the capability.
const NO_DIRECTIONAL_DERIVATIVES: &str = "providesDirectionalDerivative = false";
const NO_INPUT_DERIVATIVES: &str = "canInterpolateInputs = false";
const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder = 0";

/// What the log says of a call that needs a capability: `says` where the
/// model has it, else the refusal that names the capability (checked before
/// anything but the pointers).
fn needs<'a>(has: bool, refusal: &'a str, says: &[&'a str]) -> Vec<&'a str> {
    if has { says.to_vec() } else { vec![refusal] }
}

/// The variables the derivative calls use.
struct Derivatives {
    /// An output and an input it depends on (any output and input where the
    /// model lists no dependency).
    unknown: u32,
    known: u32,
    /// An input for fmi2SetRealInputDerivatives: a continuous one if any.
    interpolated: u32,
    directional: bool,
    interpolates: bool,
    max_input_order: usize,
    max_output_order: usize,
}

impl Derivatives {
    fn of<T: Target>(roles: &Roles) -> Self {
        let (unknown, known) = roles.dependency.unwrap_or((roles.output, roles.input));
        let has = capabilities::<T::M>();
        Self {
            unknown,
            known,
            interpolated: roles.continuous_input.unwrap_or(roles.input),
            directional: has.provides_directional_derivative,
            interpolates: has.can_interpolate_inputs,
            max_input_order: has.max_input_derivative_order,
            max_output_order: has.max_output_derivative_order,
        }
    }
}

fn name<T: Target>(vr: u32) -> &'static str {
    T::M::variables()[vr as usize].name
}

pub fn null_arrays_with_nonzero_lengths<T: Target>() {
    let roles = Roles::of::<T>();
    let d = Derivatives::of::<T>(&roles);
    let api = T::API;
    let (output, input) = (roles.output, roles.input);
    let (unknown, known, interpolated) = (d.unknown, d.known, d.interpolated);
    check::<T>(vec![
        case(
            STEPPING,
            "fmi2GetReal(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2GetReal)(f.c, &output, 1, ptr::null_mut()) },
        ),
        case(STEPPING, "fmi2SetReal(vr = NULL)", &["vr[] is NULL"], move |f| unsafe {
            (api.fmi2SetReal)(f.c, null(), 1, &1.0)
        }),
        case(
            STEPPING,
            "fmi2SetReal(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2SetReal)(f.c, &input, 1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetInteger(vr = NULL)",
            &["vr[] is NULL"],
            move |f| unsafe {
                let mut i = 0;
                (api.fmi2GetInteger)(f.c, null(), 1, &mut i)
            },
        ),
        case(
            STEPPING,
            "fmi2SetInteger(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2SetInteger)(f.c, &input, 1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetBoolean(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2GetBoolean)(f.c, &0, 1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetBoolean(vr = NULL)",
            &["vr[] is NULL"],
            move |f| unsafe { (api.fmi2SetBoolean)(f.c, null(), 3, &1) },
        ),
        case(
            STEPPING,
            "fmi2GetString(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2GetString)(f.c, &0, 1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetString(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2SetString)(f.c, &0, 1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(vUnknown_ref = NULL)",
            &["vUnknown_ref[] is NULL"],
            move |f| unsafe {
                let mut d = 0.0;
                (api.fmi2GetDirectionalDerivative)(f.c, null(), 1, &known, 1, &1.0, &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(vKnown_ref = NULL)",
            &["vKnown_ref[] is NULL"],
            move |f| unsafe {
                let mut d = 0.0;
                (api.fmi2GetDirectionalDerivative)(f.c, &unknown, 1, null(), 1, &1.0, &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(dvKnown = NULL)",
            &["dvKnown[] is NULL"],
            move |f| unsafe {
                let mut d = 0.0;
                (api.fmi2GetDirectionalDerivative)(f.c, &unknown, 1, &known, 1, null(), &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetDirectionalDerivative(dvUnknown = NULL)",
            &["dvUnknown[] is NULL"],
            move |f| unsafe { (api.fmi2GetDirectionalDerivative)(f.c, &unknown, 1, &known, 1, &1.0, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetRealInputDerivatives(order = NULL)",
            &["order[] is NULL"],
            move |f| unsafe { (api.fmi2SetRealInputDerivatives)(f.c, &interpolated, 1, null(), &1.0) },
        ),
        case(
            STEPPING,
            "fmi2SetRealInputDerivatives(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2SetRealInputDerivatives)(f.c, &interpolated, 1, &1, null()) },
        ),
        case(
            STEPPING,
            "fmi2GetRealOutputDerivatives(vr = NULL)",
            &["vr[] is NULL"],
            move |f| unsafe {
                let mut d = 0.0;
                (api.fmi2GetRealOutputDerivatives)(f.c, null(), 1, &1, &mut d)
            },
        ),
        case(
            STEPPING,
            "fmi2GetRealOutputDerivatives(value = NULL)",
            &["value[] is NULL"],
            move |f| unsafe { (api.fmi2GetRealOutputDerivatives)(f.c, &output, 1, &1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetDebugLogging(categories = NULL)",
            &["categories[] is NULL"],
            move |f| unsafe { (api.fmi2SetDebugLogging)(f.c, 1, 2, null()) },
        ),
        case(
            STEPPING,
            "fmi2SetDebugLogging(categories[1] = NULL)",
            &["categories[1] is NULL"],
            move |f| unsafe {
                let entries: [fmi2String; 2] = [c"logCalls".as_ptr(), ptr::null()];
                (api.fmi2SetDebugLogging)(f.c, 1, 2, entries.as_ptr())
            },
        ),
        case(
            STEPPING,
            "fmi2GetFMUstate(FMUstate = NULL)",
            &["FMUstate is NULL"],
            move |f| unsafe { (api.fmi2GetFMUstate)(f.c, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2FreeFMUstate(FMUstate = NULL)",
            &["FMUstate is NULL"],
            move |f| unsafe { (api.fmi2FreeFMUstate)(f.c, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SetFMUstate(NULL)",
            &["the FMU state is NULL"],
            move |f| unsafe { (api.fmi2SetFMUstate)(f.c, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SerializedFMUstateSize(size = NULL)",
            &["size is NULL"],
            move |f| unsafe { (api.fmi2SerializedFMUstateSize)(f.c, f.state(), ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2SerializeFMUstate(serializedState = NULL)",
            &["serializedState[] is NULL"],
            move |f| unsafe {
                let s = f.state();
                let size = f.serialize(s).len();
                (api.fmi2SerializeFMUstate)(f.c, s, ptr::null_mut(), size)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate(serializedState = NULL)",
            &["serializedState[] is NULL"],
            move |f| unsafe {
                let mut s: fmi2FMUstate = ptr::null_mut();
                (api.fmi2DeSerializeFMUstate)(f.c, null(), 10, &mut s)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate(FMUstate = NULL)",
            &["FMUstate is NULL"],
            move |f| unsafe {
                let bytes = f.serialize(f.state());
                (api.fmi2DeSerializeFMUstate)(f.c, bytes.as_ptr().cast(), bytes.len(), ptr::null_mut())
            },
        ),
        case(
            STEPPING,
            "fmi2GetStatus(value = NULL)",
            &["value is NULL"],
            move |f| unsafe { (api.fmi2GetStatus)(f.c, 0, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetRealStatus(value = NULL)",
            &["value is NULL"],
            move |f| unsafe { (api.fmi2GetRealStatus)(f.c, 2, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetBooleanStatus(value = NULL)",
            &["value is NULL"],
            move |f| unsafe { (api.fmi2GetBooleanStatus)(f.c, 3, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetStringStatus(value = NULL)",
            &["value is NULL"],
            move |f| unsafe { (api.fmi2GetStringStatus)(f.c, 1, ptr::null_mut()) },
        ),
        case(
            STEPPING,
            "fmi2GetIntegerStatus(value = NULL)",
            &["value is NULL"],
            move |f| unsafe { (api.fmi2GetIntegerStatus)(f.c, 0, ptr::null_mut()) },
        ),
    ]);
}

pub fn unknown_value_references<T: Target>() {
    let roles = Roles::of::<T>();
    let d = Derivatives::of::<T>(&roles);
    let api = T::API;
    let n = T::M::variables().len() as u32;
    let (output, parameter) = (roles.output, roles.parameter);
    let valid = roles.other_value(parameter);
    let (unknown, known, interpolated) = (d.unknown, d.known, d.interpolated);
    for bad in [n, 999.max(n + 1), u32::MAX] {
        let unknown_vr = format!("unknown value reference {bad}");
        let says: &[&str] = &[&unknown_vr];
        check::<T>(vec![
            case(STEPPING, "fmi2GetReal", says, move |f| unsafe {
                let vrs = [output, bad];
                let mut x = [0.0; 2];
                (api.fmi2GetReal)(f.c, vrs.as_ptr(), 2, x.as_mut_ptr())
            }),
            case(Reached::InitializationMode, "fmi2SetReal", says, move |f| unsafe {
                // The first one valid: none of the two is applied.
                let vrs = [parameter, bad];
                (api.fmi2SetReal)(f.c, vrs.as_ptr(), 2, [valid, 1.0].as_ptr())
            }),
            case(STEPPING, "fmi2GetInteger", says, move |f| unsafe {
                let mut i = 0;
                (api.fmi2GetInteger)(f.c, &bad, 1, &mut i)
            }),
            case(STEPPING, "fmi2SetInteger", says, move |f| unsafe {
                (api.fmi2SetInteger)(f.c, &bad, 1, &1)
            }),
            case(STEPPING, "fmi2SetBoolean", says, move |f| unsafe {
                (api.fmi2SetBoolean)(f.c, &bad, 1, &1)
            }),
            case(STEPPING, "fmi2GetString", says, move |f| unsafe {
                let mut s: fmi2String = ptr::null();
                (api.fmi2GetString)(f.c, &bad, 1, &mut s)
            }),
            case(
                STEPPING,
                "fmi2GetDirectionalDerivative (unknown)",
                &needs(d.directional, NO_DIRECTIONAL_DERIVATIVES, says),
                move |f| unsafe {
                    let mut d = 0.0;
                    (api.fmi2GetDirectionalDerivative)(f.c, &bad, 1, &known, 1, &1.0, &mut d)
                },
            ),
            case(
                STEPPING,
                "fmi2GetDirectionalDerivative (known)",
                &needs(d.directional, NO_DIRECTIONAL_DERIVATIVES, says),
                move |f| unsafe {
                    let mut d = 0.0;
                    (api.fmi2GetDirectionalDerivative)(f.c, &unknown, 1, &bad, 1, &1.0, &mut d)
                },
            ),
            case(
                STEPPING,
                "fmi2SetRealInputDerivatives",
                &needs(d.interpolates, NO_INPUT_DERIVATIVES, says),
                move |f| unsafe {
                    let vrs = [interpolated, bad];
                    (api.fmi2SetRealInputDerivatives)(f.c, vrs.as_ptr(), 2, [1, 1].as_ptr(), [1.0, 1.0].as_ptr())
                },
            ),
            case(
                STEPPING,
                "fmi2GetRealOutputDerivatives",
                &needs(d.max_output_order > 0, NO_OUTPUT_DERIVATIVES, says),
                move |f| unsafe {
                    let mut d = 0.0;
                    (api.fmi2GetRealOutputDerivatives)(f.c, &bad, 1, &1, &mut d)
                },
            ),
        ]);
    }
}

pub fn wrong_types<T: Target>() {
    // A Real variable through the Integer, Boolean and String calls (and an
    // Integer one through the Real and Boolean calls, where there is one).
    let roles = Roles::of::<T>();
    let api = T::API;
    let (input, output, parameter) = (roles.input, roles.output, roles.parameter);
    let (i, o, p) = (name::<T>(input), name::<T>(output), name::<T>(parameter));
    let exact = format!("{p} (value reference {parameter}) is a Real, not an Integer");
    let mut cases: Vec<Case<T>> = vec![
        case(
            STEPPING,
            format!("fmi2SetInteger({i})"),
            &[i, "is a Real, not an Integer"],
            move |f| unsafe { (api.fmi2SetInteger)(f.c, &input, 1, &100) },
        ),
        case(
            Reached::Instantiated,
            format!("fmi2SetInteger({p})"),
            &[&exact],
            move |f| unsafe { (api.fmi2SetInteger)(f.c, &parameter, 1, &30) },
        ),
        case(
            STEPPING,
            format!("fmi2GetInteger({o})"),
            &[o, "is a Real, not an Integer"],
            move |f| unsafe {
                let mut i = 0;
                (api.fmi2GetInteger)(f.c, &output, 1, &mut i)
            },
        ),
        case(
            STEPPING,
            format!("fmi2SetBoolean({i})"),
            &[i, "is a Real, not a Boolean"],
            move |f| unsafe { (api.fmi2SetBoolean)(f.c, &input, 1, &1) },
        ),
        case(
            STEPPING,
            format!("fmi2GetBoolean({o})"),
            &[o, "is a Real, not a Boolean"],
            move |f| unsafe {
                let mut b = 0;
                (api.fmi2GetBoolean)(f.c, &output, 1, &mut b)
            },
        ),
        case(
            STEPPING,
            format!("fmi2SetString({i})"),
            &[i, "is a Real, not a String"],
            move |f| unsafe { (api.fmi2SetString)(f.c, &input, 1, &c"490".as_ptr()) },
        ),
        case(
            STEPPING,
            format!("fmi2GetString({o})"),
            &[o, "is a Real, not a String"],
            move |f| unsafe {
                let mut s: fmi2String = ptr::null();
                (api.fmi2GetString)(f.c, &output, 1, &mut s)
            },
        ),
    ];
    if let Some(integer) = roles.integer_parameter {
        let n = name::<T>(integer);
        let exact = format!("{n} (value reference {integer}) is an Integer, not a Real");
        let value = roles.other_value(integer);
        cases.extend([
            case(
                Reached::Instantiated,
                format!("fmi2SetReal({n})"),
                &[&exact],
                move |f| unsafe { (api.fmi2SetReal)(f.c, &integer, 1, &value) },
            ),
            case(STEPPING, format!("fmi2GetReal({n})"), &[&exact], move |f| unsafe {
                let mut x = 0.0;
                (api.fmi2GetReal)(f.c, &integer, 1, &mut x)
            }),
            case(
                STEPPING,
                format!("fmi2GetBoolean({n})"),
                &[n, "is an Integer, not a Boolean"],
                move |f| unsafe {
                    let mut b = 0;
                    (api.fmi2GetBoolean)(f.c, &integer, 1, &mut b)
                },
            ),
        ]);
    }
    check(cases);
}

pub fn causality_and_variability<T: Target>() {
    // Fixed parameters are fixed after fmi2ExitInitializationMode; outputs
    // and calculated parameters are never set (through the call of their
    // type, so that the type is not what refuses them).
    let api = T::API;
    let table = T::M::variables();
    let mut cases: Vec<Case<T>> = Vec::new();
    let mut covered = 0;
    for (i, var) in table.iter().enumerate() {
        let vr = i as u32;
        let name = var.name;
        let set = move |f: &Fmu<T>| match var.ty() {
            Type::Real => unsafe { (api.fmi2SetReal)(f.c, &vr, 1, &1.0) },
            Type::Integer => unsafe { (api.fmi2SetInteger)(f.c, &vr, 1, &1) },
        };
        match (var.causality, var.variability) {
            (Causality::Parameter, Variability::Fixed) => {
                cases.push(case(STEPPING, name, &[name, "before fmi2ExitInitializationMode"], set));
                covered += 1;
            }
            (Causality::Output | Causality::CalculatedParameter, _) => {
                for state in [Reached::Instantiated, Reached::InitializationMode, STEPPING] {
                    cases.push(case(state, name, &[name, "cannot be set"], set));
                }
                covered += 1;
            }
            // Tunable parameters and inputs are settable while stepping.
            (Causality::Parameter | Causality::Input, _) => {}
        }
    }
    let settable = table.iter().filter(|v| v.is_settable_while_stepping()).count();
    assert_eq!(
        covered + settable,
        table.len(),
        "every variable is either settable or refused"
    );
    assert!(!cases.is_empty());
    check(cases);
}

/// Values that a variable's rule refuses, with the reason the message must
/// give (the framework's wording, written out here rather than asked of it).
fn refused_by(validity: Validity) -> Vec<(f64, &'static str)> {
    let mut values = vec![
        (f64::NAN, "must be finite"),
        (f64::INFINITY, "must be finite"),
        (f64::NEG_INFINITY, "must be finite"),
    ];
    match validity {
        Validity::Finite => {}
        Validity::Positive => values.extend([(0.0, "must be > 0"), (-0.0, "must be > 0"), (-1e-300, "must be > 0")]),
        Validity::NonNegative => values.extend([(-1e-300, "must be >= 0"), (-1.0, "must be >= 0")]),
        Validity::Fraction => values.extend([
            (0.0, "must be in (0, 1]"),
            (1.0 + f64::EPSILON, "must be in (0, 1]"),
            (-1.0, "must be in (0, 1]"),
        ]),
        Validity::Range(min, max) => {
            values.extend([(min.next_down(), "is out of range"), (max.next_up(), "is out of range")])
        }
    }
    values
}

pub fn values_out_of_range<T: Target>() {
    let roles = Roles::of::<T>();
    let d = Derivatives::of::<T>(&roles);
    let api = T::API;
    let table = T::M::variables();
    let mut cases: Vec<Case<T>> = Vec::new();
    for (i, var) in table.iter().enumerate() {
        let vr = i as u32;
        let name = var.name;
        let states: &[Reached] = match var.causality {
            Causality::Parameter => &[Reached::Instantiated, Reached::InitializationMode],
            Causality::Input => &[Reached::Instantiated, STEPPING],
            _ => continue,
        };
        let ok = roles.other_value(vr);
        for &state in states {
            match var.ty() {
                Type::Real => {
                    for (value, why) in refused_by(var.validity) {
                        cases.push(case(state, name, &[name, why, "was not applied"], move |f| unsafe {
                            // With a valid value first: neither is applied.
                            let vrs = [vr, vr];
                            (api.fmi2SetReal)(f.c, vrs.as_ptr(), 2, [ok, value].as_ptr())
                        }));
                    }
                }
                Type::Integer => {
                    let Validity::Range(min, max) = var.validity else {
                        continue;
                    };
                    // Just outside the range, where an i32 can say so.
                    for value in [min - 1.0, max + 1.0] {
                        if value < f64::from(i32::MIN) || value > f64::from(i32::MAX) {
                            continue;
                        }
                        let (ok, value) = (ok as i32, value as i32);
                        cases.push(case(
                            state,
                            name,
                            &[name, "is out of range", "was not applied"],
                            move |f| unsafe {
                                let vrs = [vr, vr];
                                (api.fmi2SetInteger)(f.c, vrs.as_ptr(), 2, [ok, value].as_ptr())
                            },
                        ));
                    }
                }
            }
        }
    }
    // Input derivatives: a valid one first, then one that is not.
    let interpolated = d.interpolated;
    let interpolated_name = name::<T>(interpolated);
    let max = d.max_input_order as i32;
    for (value, order, why) in [
        (f64::NAN, 1, "is not finite".to_owned()),
        (f64::INFINITY, max.max(1), "is not finite".to_owned()),
        (1.0, 0, "order 0".to_owned()),
        (1.0, max + 1, format!("order {}", max + 1)),
        (1.0, -1, "order -1".to_owned()),
    ] {
        let says = needs(d.interpolates, NO_INPUT_DERIVATIVES, &[interpolated_name, why.as_str()]);
        cases.push(case(STEPPING, "fmi2SetRealInputDerivatives", &says, move |f| unsafe {
            let vrs = [interpolated, interpolated];
            (api.fmi2SetRealInputDerivatives)(f.c, vrs.as_ptr(), 2, [1, order].as_ptr(), [0.5, value].as_ptr())
        }));
    }
    let output = roles.output;
    let o = name::<T>(output);
    cases.push(case(
        STEPPING,
        "input derivative of a non-input",
        &needs(d.interpolates, NO_INPUT_DERIVATIVES, &[o, "is not an input"]),
        move |f| unsafe { (api.fmi2SetRealInputDerivatives)(f.c, &output, 1, &1, &1.0) },
    ));
    // A discrete input is held over a step: its derivatives are 0 by
    // definition, and a nonzero one is refused with the input named.
    for &vr in &roles.inputs {
        let var = &table[vr as usize];
        if var.variability != Variability::Discrete {
            continue;
        }
        cases.push(case(
            STEPPING,
            format!("{} is held over a step", var.name),
            &needs(d.interpolates, NO_INPUT_DERIVATIVES, &[var.name]),
            move |f| unsafe { (api.fmi2SetRealInputDerivatives)(f.c, &vr, 1, &1, &1.0) },
        ));
    }
    let (unknown, known, parameter, input) = (d.unknown, d.known, roles.parameter, roles.input);
    cases.push(case(
        STEPPING,
        "a NaN seed",
        &needs(
            d.directional,
            NO_DIRECTIONAL_DERIVATIVES,
            &["seed NaN", name::<T>(known)],
        ),
        move |f| unsafe {
            let mut d = 0.0;
            (api.fmi2GetDirectionalDerivative)(f.c, &unknown, 1, &known, 1, &f64::NAN, &mut d)
        },
    ));
    cases.push(case(
        STEPPING,
        "a parameter as a known after initialization",
        &needs(
            d.directional,
            NO_DIRECTIONAL_DERIVATIVES,
            &[name::<T>(parameter), "not a known"],
        ),
        move |f| unsafe {
            let mut d = 0.0;
            (api.fmi2GetDirectionalDerivative)(f.c, &unknown, 1, &parameter, 1, &1.0, &mut d)
        },
    ));
    cases.push(case(
        STEPPING,
        "an input as an unknown",
        &needs(
            d.directional,
            NO_DIRECTIONAL_DERIVATIVES,
            &[name::<T>(input), "not an unknown"],
        ),
        move |f| unsafe {
            let mut d = 0.0;
            (api.fmi2GetDirectionalDerivative)(f.c, &input, 1, &known, 1, &1.0, &mut d)
        },
    ));
    let order = d.max_output_order as i32 + 1;
    let too_high = format!("order {order}");
    cases.push(case(
        STEPPING,
        format!("an output derivative of order {order}"),
        &needs(d.max_output_order > 0, NO_OUTPUT_DERIVATIVES, &[&too_high, o]),
        move |f| unsafe {
            let mut d = 0.0;
            (api.fmi2GetRealOutputDerivatives)(f.c, &output, 1, &order, &mut d)
        },
    ));
    check(cases);
}

pub fn communication_steps<T: Target>() {
    // After `driven_to`, the FMU's time is 10 * 1 ms.
    let t = 10.0 * 1e-3;
    let api = T::API;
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
        cases.push(case::<T>(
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
        cases.push(case::<T>(
            STEPPING,
            "currentCommunicationPoint",
            &["currentCommunicationPoint", "is not the FMU's time"],
            move |f| f.step(from, 1e-3),
        ));
    }
    check(cases);
    // A step whose end overflows the time, from a start time near the top.
    // 1e300 rather than f64::MAX: a model whose outputs go through a phase
    // 2 pi f t (a sine of the time) overflows that phase at f64::MAX with
    // any f > 1/(2 pi), but not at 1e300; 1e300 + f64::MAX overflows still.
    let start = 1e300;
    let fmu = Fmu::<T>::instantiate("late");
    unsafe {
        assert_eq!((api.fmi2SetupExperiment)(fmu.c, 0, 0.0, start, 0, 0.0), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(fmu.c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(fmu.c), OK, "{:?}", fmu.log.messages());
    }
    assert_eq!(start + f64::MAX, f64::INFINITY);
    let before = fmu.values();
    assert_eq!(fmu.step(start, f64::MAX), ERROR);
    assert!(fmu.log.last().contains("not a finite time"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
    // Within the rounding of the importer's arithmetic (1000 ulps): accepted.
    let fmu = Fmu::<T>::driven_to(STEPPING);
    assert_eq!(fmu.step(t * (1.0 + 500.0 * f64::EPSILON), 1e-3), OK);
    // A stopTime is kept: a step past it is refused, one up to it is not.
    let fmu = Fmu::<T>::instantiate("stop");
    unsafe {
        assert_eq!((api.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 1, 0.5), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(fmu.c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(fmu.c), OK);
    }
    assert_eq!(fmu.step(0.0, 0.25), OK);
    let before = fmu.values();
    assert_eq!(fmu.step(0.25, 0.5), ERROR);
    assert!(fmu.log.last().contains("passes the stopTime 0.5"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
    let fmu = Fmu::<T>::instantiate("stop");
    unsafe {
        assert_eq!((api.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 1, 0.5), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(fmu.c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(fmu.c), OK);
    }
    assert_eq!(fmu.step(0.0, 0.25), OK);
    assert_eq!(
        fmu.step(0.25, 0.25),
        OK,
        "a step up to the stopTime: {:?}",
        fmu.log.messages()
    );
}

pub fn no_set_fmu_state_prior_to_current_point_either_value<T: Target>() {
    // The flag promises the master will not roll back; the FMU keeps no
    // history either way, so every value is accepted and gives the same run.
    let api = T::API;
    let runs: Vec<Vec<u64>> = [0, 1, 2, -1]
        .into_iter()
        .map(|flag| {
            let fmu = Fmu::<T>::driven_to(STEPPING);
            for i in 10..110 {
                let t = i as f64 * 1e-3;
                let status = unsafe { (api.fmi2DoStep)(fmu.c, t, (i + 1) as f64 * 1e-3 - t, flag) };
                assert_eq!(status, OK, "flag {flag}: {:?}", fmu.log.messages());
            }
            fmu.get_all().into_iter().map(f64::to_bits).collect()
        })
        .collect();
    assert!(runs.windows(2).all(|w| w[0] == w[1]));
    // And a rollback after a step that said "no rollback" still works (the
    // flag is a promise of the master, not a limit of the FMU).
    let fmu = Fmu::<T>::driven_to(STEPPING);
    let saved = fmu.state();
    let at = fmu.values();
    assert_eq!(unsafe { (api.fmi2DoStep)(fmu.c, 10.0 * 1e-3, 1e-3, 1) }, OK);
    assert_ne!(fmu.values(), at, "the step changed the state");
    assert_eq!(unsafe { (api.fmi2SetFMUstate)(fmu.c, saved) }, OK);
    assert_eq!(fmu.values(), at);
}

pub fn setup_experiment_arguments<T: Target>() {
    let api = T::API;
    let mut cases = Vec::new();
    for (start, stop_defined, stop, why) in [
        (f64::NAN, 0, 0.0, "startTime = NaN is not finite"),
        (f64::INFINITY, 0, 0.0, "startTime = inf is not finite"),
        (1.0, 1, 0.5, "stopTime = 0.5 is not finite and >= startTime = 1"),
        (0.0, 1, f64::NAN, "stopTime = NaN"),
        (0.0, 1, f64::INFINITY, "stopTime = inf"),
    ] {
        cases.push(case::<T>(
            Reached::Instantiated,
            "fmi2SetupExperiment",
            &[why],
            move |f| unsafe { (api.fmi2SetupExperiment)(f.c, 0, 0.0, start, stop_defined, stop) },
        ));
    }
    check(cases);
    // An undefined stopTime is not looked at.
    let fmu = Fmu::<T>::instantiate("stop");
    assert_eq!(
        unsafe { (api.fmi2SetupExperiment)(fmu.c, 0, f64::NAN, 0.0, 0, f64::NAN) },
        OK
    );
}

pub fn fmu_state_arguments<T: Target>() {
    let api = T::API;
    check::<T>(vec![
        case(
            STEPPING,
            "a freed FMU state",
            &["is not an FMU state of this instance (or was freed)"],
            move |f| unsafe {
                let mut s = f.state();
                assert_eq!((api.fmi2FreeFMUstate)(f.c, &mut s), OK);
                let stale = f.state(); // may reuse the address: freed and taken again is fine
                let mut other = stale;
                (api.fmi2FreeFMUstate)(f.c, &mut other);
                (api.fmi2SetFMUstate)(f.c, stale)
            },
        ),
        case(
            STEPPING,
            "another instance's FMU state",
            &["is not an FMU state of this instance"],
            move |f| unsafe {
                let other = Fmu::<T>::driven_to(STEPPING);
                let s = other.state();
                let status = (api.fmi2SetFMUstate)(f.c, s);
                drop(other);
                status
            },
        ),
        case(
            STEPPING,
            "a pointer that is no FMU state",
            &["is not an FMU state of this instance"],
            move |f| unsafe {
                let mut fake = [0u64; 64];
                (api.fmi2SetFMUstate)(f.c, fake.as_mut_ptr().cast())
            },
        ),
        case(
            STEPPING,
            "fmi2GetFMUstate into a slot holding a foreign pointer",
            &["is neither NULL nor an FMU state of this instance"],
            move |f| unsafe {
                let mut fake = [0u64; 64];
                let mut slot: fmi2FMUstate = fake.as_mut_ptr().cast();
                (api.fmi2GetFMUstate)(f.c, &mut slot)
            },
        ),
        case(
            STEPPING,
            "fmi2FreeFMUstate of a foreign pointer",
            &["is not an FMU state of this instance"],
            move |f| unsafe {
                let mut fake = [0u64; 64];
                let mut slot: fmi2FMUstate = fake.as_mut_ptr().cast();
                (api.fmi2FreeFMUstate)(f.c, &mut slot)
            },
        ),
        case(
            STEPPING,
            "fmi2SerializeFMUstate with a wrong size",
            &["size = ", "fmi2SerializedFMUstateSize"],
            move |f| unsafe {
                let s = f.state();
                let size = f.serialize(s).len();
                let mut bytes = vec![0u8; size + 1];
                (api.fmi2SerializeFMUstate)(f.c, s, bytes.as_mut_ptr().cast(), size + 1)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate of nothing",
            &["not a serialized FMU state of this FMU"],
            move |f| unsafe {
                let mut s: fmi2FMUstate = ptr::null_mut();
                (api.fmi2DeSerializeFMUstate)(f.c, c"".as_ptr(), 0, &mut s)
            },
        ),
        case(
            STEPPING,
            "fmi2DeSerializeFMUstate of a state of another FMU",
            &["not of this FMU"],
            move |f| unsafe {
                let mut bytes = f.serialized_now();
                // The GUID's first hex digit, another one.
                let at = fmi_state_offset::<T>(&bytes) - guid::<T>().as_bytes().len() + 1;
                bytes[at] = if bytes[at] == b'0' { b'1' } else { b'0' };
                let mut s: fmi2FMUstate = ptr::null_mut();
                (api.fmi2DeSerializeFMUstate)(f.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
            },
        ),
    ]);
}

pub fn status_kinds<T: Target>() {
    let api = T::API;
    check::<T>(vec![
        case(STEPPING, "kind 99", &["99 is not an fmi2StatusKind"], move |f| unsafe {
            let mut x = 0.0;
            (api.fmi2GetRealStatus)(f.c, 99, &mut x)
        }),
        case(STEPPING, "kind -1", &["-1 is not an fmi2StatusKind"], move |f| unsafe {
            let mut s = 0;
            (api.fmi2GetStatus)(f.c, -1, &mut s)
        }),
        case(
            STEPPING,
            "a Real kind through fmi2GetStatus",
            &["LastSuccessfulTime is not a status of type fmi2Status"],
            move |f| unsafe {
                let mut s = 0;
                (api.fmi2GetStatus)(f.c, 2, &mut s)
            },
        ),
        case(
            STEPPING,
            "an unknown log category",
            &["unknown log category \"logEverything\""],
            move |f| unsafe { (api.fmi2SetDebugLogging)(f.c, 1, 1, [c"logEverything".as_ptr()].as_ptr()) },
        ),
    ]);
}

/// Every function that takes an instance, called with `c`.
fn every_call<T: Target>(c: fmi2Component) -> Vec<(&'static str, fmi2Status)> {
    let api = T::API;
    let roles = Roles::of::<T>();
    let d = Derivatives::of::<T>(&roles);
    let mut x = [0.0; 4];
    let mut i = [0; 4];
    let mut s: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    let mut text: fmi2String = ptr::null();
    let vrs = [roles.parameter, roles.output];
    unsafe {
        vec![
            ("fmi2SetDebugLogging", (api.fmi2SetDebugLogging)(c, 1, 0, null())),
            ("fmi2SetupExperiment", (api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0)),
            ("fmi2EnterInitializationMode", (api.fmi2EnterInitializationMode)(c)),
            ("fmi2ExitInitializationMode", (api.fmi2ExitInitializationMode)(c)),
            ("fmi2Terminate", (api.fmi2Terminate)(c)),
            ("fmi2Reset", (api.fmi2Reset)(c)),
            ("fmi2GetReal", (api.fmi2GetReal)(c, vrs.as_ptr(), 2, x.as_mut_ptr())),
            (
                "fmi2GetInteger",
                (api.fmi2GetInteger)(c, vrs.as_ptr(), 0, i.as_mut_ptr()),
            ),
            (
                "fmi2GetBoolean",
                (api.fmi2GetBoolean)(c, vrs.as_ptr(), 0, i.as_mut_ptr()),
            ),
            ("fmi2GetString", (api.fmi2GetString)(c, vrs.as_ptr(), 0, &mut text)),
            ("fmi2SetReal", (api.fmi2SetReal)(c, vrs.as_ptr(), 1, x.as_ptr())),
            ("fmi2SetInteger", (api.fmi2SetInteger)(c, vrs.as_ptr(), 0, i.as_ptr())),
            ("fmi2SetBoolean", (api.fmi2SetBoolean)(c, vrs.as_ptr(), 0, i.as_ptr())),
            ("fmi2SetString", (api.fmi2SetString)(c, vrs.as_ptr(), 0, &text)),
            ("fmi2GetFMUstate", (api.fmi2GetFMUstate)(c, &mut s)),
            ("fmi2SetFMUstate", (api.fmi2SetFMUstate)(c, s)),
            ("fmi2FreeFMUstate", (api.fmi2FreeFMUstate)(c, &mut s)),
            (
                "fmi2SerializedFMUstateSize",
                (api.fmi2SerializedFMUstateSize)(c, s, &mut size),
            ),
            (
                "fmi2SerializeFMUstate",
                (api.fmi2SerializeFMUstate)(c, s, ptr::null_mut(), 0),
            ),
            (
                "fmi2DeSerializeFMUstate",
                (api.fmi2DeSerializeFMUstate)(c, null(), 0, &mut s),
            ),
            (
                "fmi2GetDirectionalDerivative",
                (api.fmi2GetDirectionalDerivative)(c, &d.unknown, 1, &d.known, 1, &1.0, x.as_mut_ptr()),
            ),
            (
                "fmi2SetRealInputDerivatives",
                (api.fmi2SetRealInputDerivatives)(c, &d.interpolated, 1, &1, &1.0),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                (api.fmi2GetRealOutputDerivatives)(c, &roles.output, 1, &1, x.as_mut_ptr()),
            ),
            ("fmi2DoStep", (api.fmi2DoStep)(c, 0.0, 1e-3, 0)),
            ("fmi2CancelStep", (api.fmi2CancelStep)(c)),
            ("fmi2GetStatus", (api.fmi2GetStatus)(c, 0, i.as_mut_ptr())),
            ("fmi2GetRealStatus", (api.fmi2GetRealStatus)(c, 2, x.as_mut_ptr())),
            ("fmi2GetIntegerStatus", (api.fmi2GetIntegerStatus)(c, 0, i.as_mut_ptr())),
            ("fmi2GetBooleanStatus", (api.fmi2GetBooleanStatus)(c, 3, i.as_mut_ptr())),
            ("fmi2GetStringStatus", (api.fmi2GetStringStatus)(c, 1, &mut text)),
        ]
    }
}

pub fn null_and_foreign_instances<T: Target>() {
    // NULL, a pointer to memory that is no instance, and a misaligned one:
    // every call refuses them without touching more than the cookie word.
    let mut foreign = vec![0u64; 1024];
    let misaligned = unsafe { foreign.as_mut_ptr().cast::<u8>().add(1) }.cast();
    for c in [ptr::null_mut(), foreign.as_mut_ptr().cast(), misaligned] {
        let results = every_call::<T>(c);
        assert_eq!(results.len(), 30);
        for (name, status) in results {
            assert_eq!(status, ERROR, "{name} on {c:p}");
        }
        unsafe { (T::API.fmi2FreeInstance)(c) };
    }
    assert!(
        foreign.iter().all(|&w| w == 0),
        "nothing was written to the foreign memory"
    );
}

pub fn instantiate_arguments<T: Target>() {
    let api = T::API;
    let log = Log::default();
    let functions = callbacks(&log);
    let guid = guid::<T>();
    let try_with = |name: fmi2String, fmu_type: i32, guid: fmi2String, resources: fmi2String| unsafe {
        let c = (api.fmi2Instantiate)(name, fmu_type, guid, resources, &functions, 0, 0);
        let made = !c.is_null();
        (api.fmi2FreeInstance)(c);
        made
    };
    let name = c"i".as_ptr();
    // fmi2ModelExchange where the model does not offer it (the Model
    // Exchange tests instantiate those that do).
    let model_exchange = fmu_framework::capabilities::<T::M>().model_exchange;
    let refused_types = [
        (0, "Co-Simulation only, not Model Exchange"),
        (2, "fmuType = 2 is not an fmi2Type"),
        (-1, "fmuType = -1 is not an fmi2Type"),
        (i32::MAX, "is not an fmi2Type"),
    ];
    for (fmu_type, why) in refused_types.into_iter().filter(|&(t, _)| t != 0 || !model_exchange) {
        assert!(!try_with(name, fmu_type, guid.as_ptr(), null()));
        assert!(log.last().contains(why), "{}", log.last());
    }
    // Empty, the model's name in braces, and the GUID with one digit changed.
    let mut near = guid.as_bytes().to_vec();
    let at = near.iter().position(u8::is_ascii_hexdigit).expect("a hex digit");
    near[at] = if near[at] == b'0' { b'1' } else { b'0' };
    for bad in [
        c(""),
        c(&format!("{{{}}}", T::M::INFO.model_identifier)),
        c(std::str::from_utf8(&near).unwrap()),
    ] {
        assert!(!try_with(name, 1, bad.as_ptr(), null()));
        assert!(
            log.last().contains("does not match this FMU's") && log.last().contains("GUID"),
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
    assert!(unsafe { (api.fmi2Instantiate)(name, 1, guid.as_ptr(), null(), ptr::null(), 0, 0) }.is_null());
    let silent = fmi2CallbackFunctions {
        logger: None,
        ..callbacks(&log)
    };
    let c = unsafe { (api.fmi2Instantiate)(name, 1, guid.as_ptr(), null(), &silent, 0, 1) };
    assert!(!c.is_null());
    assert_eq!(unsafe { (api.fmi2DoStep)(c, 0.0, -1.0, 0) }, ERROR);
    unsafe { (api.fmi2FreeInstance)(c) };
}

/// The value of attribute `name` of the modelDescription's `<CoSimulation>`.
fn co_simulation_attribute(xml: &str, name: &str) -> String {
    let (_, element) = xml.split_once("<CoSimulation ").expect("a CoSimulation element");
    let element = element.split('>').next().expect("the element ends");
    let element = format!(" {element}");
    let (_, rest) = element
        .split_once(&format!(" {name}=\""))
        .unwrap_or_else(|| panic!("<CoSimulation> has no {name}"));
    rest.split('"').next().unwrap().to_owned()
}

/// The refusal of a call without the capability, on a fresh ready instance:
/// fmi2Error, the capability named, nothing changed.
fn refused_for_lack_of<T: Target>(what: &str, refusal: &str, call: impl Fn(&Fmu<T>) -> fmi2Status) {
    let fmu = Fmu::<T>::ready(&[]);
    fmu.run(10, 1e-3);
    let before = fmu.values();
    assert_eq!(call(&fmu), ERROR, "{what}: {:?}", fmu.log.messages());
    assert!(fmu.log.last().contains(refusal), "{what}: {}", fmu.log.last());
    assert_eq!(fmu.values(), before, "{what} was refused but changed values");
}

pub fn capabilities_match_the_calls<T: Target>() {
    let has = capabilities::<T::M>();
    let roles = Roles::of::<T>();
    let d = Derivatives::of::<T>(&roles);
    let api = T::API;
    let table = T::M::variables();
    // The modelDescription says what the trait's implementation provides.
    let xml = fmu_framework::xml::model_description::<T::M>().expect("the description renders");
    let attribute = |name| co_simulation_attribute(&xml, name);
    assert_eq!(
        attribute("canInterpolateInputs"),
        has.can_interpolate_inputs.to_string()
    );
    assert_eq!(
        attribute("maxOutputDerivativeOrder"),
        has.max_output_derivative_order.to_string()
    );
    assert_eq!(
        attribute("providesDirectionalDerivative"),
        has.provides_directional_derivative.to_string()
    );
    assert_eq!(
        attribute("canHandleVariableCommunicationStepSize"),
        has.variable_step_size.to_string()
    );
    assert_eq!(has.can_interpolate_inputs, has.max_input_derivative_order > 0);

    // Input derivatives: every order claimed, on every continuous input, and
    // the step after them; none where nothing is claimed.
    if has.can_interpolate_inputs {
        let fmu = Fmu::<T>::ready(&[]);
        fmu.run(10, 1e-3);
        let continuous: Vec<u32> = roles
            .inputs
            .iter()
            .copied()
            .filter(|&vr| table[vr as usize].variability == Variability::Continuous)
            .collect();
        assert!(
            !continuous.is_empty(),
            "canInterpolateInputs without a continuous input"
        );
        for &vr in &continuous {
            for order in 1..=has.max_input_derivative_order as i32 {
                let status = unsafe { (api.fmi2SetRealInputDerivatives)(fmu.c, &vr, 1, &order, &0.5) };
                assert_eq!(status, OK, "{} order {order}: {:?}", name::<T>(vr), fmu.log.messages());
            }
        }
        assert_eq!(fmu.step(fmu.time(), 1e-3), OK, "{:?}", fmu.log.messages());
    } else {
        for &vr in &roles.inputs {
            refused_for_lack_of::<T>("fmi2SetRealInputDerivatives", NO_INPUT_DERIVATIVES, |f| unsafe {
                (api.fmi2SetRealInputDerivatives)(f.c, &vr, 1, &1, &0.5)
            });
        }
    }

    // Output derivatives: every order claimed, of every output, finite, in
    // every configuration; reading them changes nothing.
    if has.max_output_derivative_order > 0 {
        for config in crate::configurations::every::<T>() {
            let fmu = Fmu::<T>::ready_in(config);
            fmu.run(10, 1e-3);
            let before: Vec<u64> = fmu.get_all().iter().map(|x| x.to_bits()).collect();
            for &vr in &roles.outputs {
                for order in 1..=has.max_output_derivative_order as i32 {
                    let mut x = f64::NAN;
                    let status = unsafe { (api.fmi2GetRealOutputDerivatives)(fmu.c, &vr, 1, &order, &mut x) };
                    let what = format!("{}: {} order {order}", config.name, name::<T>(vr));
                    assert_eq!(status, OK, "{what}: {:?}", fmu.log.messages());
                    assert!(x.is_finite(), "{what}: {x}");
                }
            }
            let after: Vec<u64> = fmu.get_all().iter().map(|x| x.to_bits()).collect();
            assert_eq!(before, after, "{}: output derivatives moved the state", config.name);
        }
    } else {
        for &vr in &roles.outputs {
            refused_for_lack_of::<T>("fmi2GetRealOutputDerivatives", NO_OUTPUT_DERIVATIVES, |f| unsafe {
                let mut x = 0.0;
                (api.fmi2GetRealOutputDerivatives)(f.c, &vr, 1, &1, &mut x)
            });
        }
    }

    // A variable communication step size: steps of other sizes work.
    if has.variable_step_size {
        let fmu = Fmu::<T>::ready(&[]);
        fmu.run(10, 1e-3);
        fmu.run(4, 2.5e-3);
        fmu.run(3, 1e-4);
    }

    // Directional derivatives: refused without the capability; with it,
    // every output's derivative w.r.t. every input agrees with a central
    // difference of the outputs through fmi2SetReal/fmi2GetReal.
    if !has.provides_directional_derivative {
        refused_for_lack_of::<T>("fmi2GetDirectionalDerivative", NO_DIRECTIONAL_DERIVATIVES, |f| unsafe {
            let mut x = 0.0;
            (api.fmi2GetDirectionalDerivative)(f.c, &d.unknown, 1, &d.known, 1, &1.0, &mut x)
        });
        return;
    }
    // A stepped instance, so that the state (and with it most partials, such
    // as those through a velocity) is away from its start values.
    let fmu = Fmu::<T>::ready(&[]);
    fmu.run(100, 1e-3);
    let mut nonzero_listed = false;
    for &known in &roles.inputs {
        let input = &table[known as usize];
        let x0 = fmu.get_vr(known);
        // The difference step: 1e-4 relative (absolute 1e-4 about 0). The
        // outputs are affine in the inputs or smooth on a scale no smaller
        // than the input's own size (a resistance in a sum R_int + R_load),
        // so the truncation error of the central difference, O(h^2), is
        // about 1e-8 relative; the rounding error, a few ulps of the output
        // over 2h, about 1e-12 relative. Both are far below the tolerance.
        let h = 1e-4 * x0.abs().max(1.0);
        // Where the input's rule refuses x0 - h (a NonNegative input at 0),
        // the one-sided second-order difference, of the same accuracy.
        let central = input.validity.check(x0 - h).is_ok();
        let points: [f64; 2] = if central {
            [x0 - h, x0 + h]
        } else {
            [x0 + h, x0 + 2.0 * h]
        };
        let sample = |x: f64| -> Vec<f64> {
            assert_eq!(
                fmu.set_vr(known, x),
                OK,
                "{} = {x}: {:?}",
                input.name,
                fmu.log.messages()
            );
            roles.outputs.iter().map(|&vr| fmu.get_vr(vr)).collect()
        };
        let at0 = sample(x0);
        let at1 = sample(points[0]);
        let at2 = sample(points[1]);
        assert_eq!(fmu.set_vr(known, x0), OK);
        for (k, &unknown) in roles.outputs.iter().enumerate() {
            let output = &table[unknown as usize];
            let fd = if central {
                (at2[k] - at1[k]) / (2.0 * h)
            } else {
                (-3.0 * at0[k] + 4.0 * at1[k] - at2[k]) / (2.0 * h)
            };
            let mut dd = f64::NAN;
            let status = unsafe { (api.fmi2GetDirectionalDerivative)(fmu.c, &unknown, 1, &known, 1, &1.0, &mut dd) };
            assert_eq!(
                status,
                OK,
                "d {} / d {}: {:?}",
                output.name,
                input.name,
                fmu.log.messages()
            );
            // Tolerance: 1e-6 relative (ample for the errors above), plus the
            // rounding floor of the difference itself: 1e3 ulps of the
            // largest output value sampled, over the step.
            let scale = [at0[k], at1[k], at2[k]].iter().fold(0.0f64, |m, y| m.max(y.abs()));
            let floor = 1e3 * f64::EPSILON * scale.max(f64::MIN_POSITIVE) / h;
            let tolerance = 1e-6 * dd.abs().max(fd.abs()) + floor;
            assert!(
                (dd - fd).abs() <= tolerance,
                "d {} / d {}: fmi2GetDirectionalDerivative {dd}, central difference {fd} (tolerance {tolerance})",
                output.name,
                input.name
            );
            // An output that does not list the input does not change with it.
            let listed = output.depends_on.contains(&input.name);
            if listed {
                nonzero_listed |= fd.abs() > floor;
            } else {
                assert!(
                    fd.abs() <= floor && dd.abs() <= floor,
                    "{} changes with {} (d = {dd}, difference {fd}) but does not list it in its dependencies",
                    output.name,
                    input.name
                );
            }
        }
    }
    if roles.dependency.is_some() {
        assert!(nonzero_listed, "every listed dependency has a zero derivative");
    }
    // And the call of the suite's other tests, for the record.
    let mut x = f64::NAN;
    let status = unsafe { (api.fmi2GetDirectionalDerivative)(fmu.c, &d.unknown, 1, &d.known, 1, &1.0, &mut x) };
    assert_eq!(status, OK);
    assert!(x.is_finite());
}
