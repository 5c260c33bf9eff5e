//! FMI 3.0's C layer, on the same [`Instance`] and the same generic
//! functions as FMI 2.0 where the two agree (the FMI 3.0 C types are the
//! FMI 2.0 ones but for `fmi3Boolean`, a C `bool`). Each function turns the
//! importer's pointers into checked slices, catches every panic, and calls
//! the instance; `export_fmi3!` (exports3.rs) defines the symbols.

use super::fmi3_types::*;
use super::*;
use crate::fmi3::Call3;
use crate::instance::{Interface, Logger};
use crate::xml3;

/// The importer's `logMessage`, as the instance's logger.
fn logger(log_message: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment) -> Logger {
    Box::new(move |s: Status, category: &str, message: &str| {
        if let Some(log) = log_message {
            let (category, message) = (c_string(category), c_string(message));
            // SAFETY: the importer's callback, called as fmi3LogMessageCallback
            // with its environment and NUL-terminated strings that outlive the call.
            unsafe { log(environment, status(s), category.as_ptr(), message.as_ptr()) };
        }
    })
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateCoSimulation`.
#[allow(clippy::too_many_arguments)] // the standard's arguments
pub unsafe fn instantiate<M: Model>(
    cached: &OnceLock<Result<Guid, ()>>,
    interface: Interface,
    instance_name: fmi3String,
    token: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    event_mode_used: fmi3Boolean,
) -> fmi3Instance {
    silence_caught_panics();
    let function = match interface {
        Interface::ModelExchange => "fmi3InstantiateModelExchange",
        Interface::CoSimulation => "fmi3InstantiateCoSimulation",
    };
    let result = catching(|| {
        let log = logger(log_message, environment);
        let refuse = |why: String| {
            log(Status::Error, "logStatusError", &format!("{function}: {why}"));
            ptr::null_mut()
        };
        // SAFETY: instanceName is NULL or a NUL-terminated C string (FMI 3.0).
        let Some(name) = (unsafe { string(instance_name) }) else {
            return refuse("instanceName is NULL".into());
        };
        if name.trim().is_empty() {
            return refuse("instanceName is empty".into());
        }
        // SAFETY: instantiationToken is NULL or a NUL-terminated C string.
        let Some(token) = (unsafe { string(token) }) else {
            return refuse("instantiationToken is NULL".into());
        };
        let expected = match cached.get_or_init(|| xml::guid::<M>().map_err(|_| ())) {
            Ok(expected) => *expected,
            Err(()) => {
                let why = xml::guid::<M>().err().unwrap_or_default();
                return refuse(format!("the model cannot be exported: {why}"));
            }
        };
        if token != expected.as_str() {
            return refuse(format!(
                "instantiationToken \"{token}\" does not match this FMU's \"{expected}\" (modelDescription.xml and binary differ)"
            ));
        }
        if interface == Interface::ModelExchange && M::MODEL_EXCHANGE.is_none() {
            return refuse("this FMU supports Co-Simulation only, not Model Exchange".into());
        }
        let instance = Instance::<M>::new(&name, expected, interface, log, logging_on).for_fmi3(event_mode_used);
        instance.trace(|| format!("{function}: instance \"{name}\" of {}", M::INFO.model_identifier));
        Box::into_raw(Box::new(Component {
            cookie: LIVE,
            instance,
            states: Vec::new(),
        }))
        .cast()
    });
    result.unwrap_or(ptr::null_mut())
}

/// `fmi3InstantiateScheduledExecution`: not offered (no `<ScheduledExecution>`).
pub unsafe fn instantiate_scheduled_execution(
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catching(|| {
        logger(log_message, environment)(
            Status::Error,
            "logStatusError",
            "fmi3InstantiateScheduledExecution: this FMU offers Model Exchange and Co-Simulation, not Scheduled Execution",
        )
    });
    ptr::null_mut()
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: size_t,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: the importer's arguments; the generic layer checks them.
    unsafe { set_debug_logging_as::<M, _>(Call3::SetDebugLogging, c, bool_to_c(logging_on), n, categories) }
}

pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours.
    unsafe {
        guarded::<M, _>(c, Call3::EnterInitializationMode, |inst, _| {
            inst.trace(|| format!("fmi3EnterInitializationMode: startTime = {start_time}, stopTime = {stop_time} (defined: {stop_time_defined})"));
            inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
            inst.enter_initialization_mode()?;
            Ok(Status::Ok)
        })
    }
}

/// The calls that take only the instance.
pub unsafe fn simple<M: Model>(c: fmi3Instance, call: Call3) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            inst.trace(|| crate::instance::Function::name(call).into());
            match call {
                Call3::ExitInitializationMode => inst.exit_initialization_mode()?,
                Call3::Terminate => inst.terminate()?,
                Call3::Reset => inst.reset()?,
                Call3::EnterContinuousTimeMode => inst.enter_continuous_time_mode()?,
                Call3::EnterEventMode => inst.enter_event_mode_fmi3()?,
                Call3::EnterStepMode => inst.enter_step_mode()?,
                Call3::EvaluateDiscreteStates => {} // no clocks: nothing to evaluate
                Call3::EnterConfigurationMode => {
                    return Err("this FMU has no structural parameters (no Configuration Mode)".into());
                }
                Call3::ExitConfigurationMode => return Err("the FMU is not in Configuration Mode".into()),
                other => return Err(format!("{} takes arguments", crate::instance::Function::name(other))),
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi3GetFloat64`: the table's Reals and the independent variable `time`.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut fmi3Float64,
    n_values: size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // arrays become slices through `slice`/`slice_mut`.
    unsafe {
        guarded::<M, _>(c, Call3::Get("fmi3GetFloat64"), |inst, _| {
            scalars(nvr, n_values)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            let out = slice_mut(values, n_values, "values[]")?;
            inst.get_float64(vrs, out, xml3::time_value_reference::<M>())?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const fmi3Float64,
    n_values: size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // arrays become slices through `slice`.
    unsafe {
        guarded::<M, _>(c, Call3::Set("fmi3SetFloat64"), |inst, _| {
            scalars(nvr, n_values)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            let values = slice(values, n_values, "values[]")?;
            inst.trace(|| format!("fmi3SetFloat64: vr = {vrs:?}, value = {values:?}"));
            refuse_time::<M>(vrs)?;
            inst.set_real(vrs, values)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut fmi3Int32,
    n_values: size_t,
) -> fmi3Status {
    // SAFETY: as `get_float64`.
    unsafe {
        guarded::<M, _>(c, Call3::Get("fmi3GetInt32"), |inst, _| {
            scalars(nvr, n_values)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            let out = slice_mut(values, n_values, "values[]")?;
            inst.get_integer(vrs, out)?;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const fmi3Int32,
    n_values: size_t,
) -> fmi3Status {
    // SAFETY: as `set_float64`.
    unsafe {
        guarded::<M, _>(c, Call3::Set("fmi3SetInt32"), |inst, _| {
            scalars(nvr, n_values)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            let values = slice(values, n_values, "values[]")?;
            inst.trace(|| format!("fmi3SetInt32: vr = {vrs:?}, value = {values:?}"));
            refuse_time::<M>(vrs)?;
            inst.set_integer(vrs, values)?;
            Ok(Status::Ok)
        })
    }
}

/// Getters and setters of the types the framework's models do not have
/// (Float32, the other integers, Boolean, String, Binary, Clock): an empty
/// call is fine, any value reference is refused with its variable's type.
pub unsafe fn other_type<M: Model>(
    c: fmi3Instance,
    call: Call3,
    type_name: &'static str,
    vr: *const fmi3ValueReference,
    nvr: size_t,
) -> fmi3Status {
    // SAFETY: as `get_float64`; the values are never touched.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            if vrs.contains(&xml3::time_value_reference::<M>()) {
                return Err(format!("time is a Float64, not {type_name}"));
            }
            inst.no_variables_of_type(type_name, vrs)?;
            Ok(Status::Ok)
        })
    }
}

/// All of this framework's variables are scalars: `nValues` is `nValueReferences`.
fn scalars(nvr: usize, n_values: usize) -> Result<(), Failure> {
    if nvr != n_values {
        return Err(format!(
            "nValues = {n_values}, but the {nvr} variables asked for are scalars (nValues = nValueReferences)"
        ));
    }
    Ok(())
}

fn refuse_time<M: Model>(vrs: &[u32]) -> Result<(), Failure> {
    let time = xml3::time_value_reference::<M>();
    if vrs.contains(&time) {
        return Err(format!(
            "time (value reference {time}) is the independent variable; set it with fmi3SetTime (Model Exchange) or fmi3DoStep"
        ));
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)] // the standard's arguments
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: size_t,
    knowns: *const fmi3ValueReference,
    n_knowns: size_t,
    seed: *const fmi3Float64,
    n_seed: size_t,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // arrays become slices through `slice`/`slice_mut`.
    unsafe {
        guarded::<M, _>(c, Call3::GetDirectionalDerivative, |inst, _| {
            if n_seed != n_knowns || n_sensitivity != n_unknowns {
                return Err(format!(
                    "nSeed = {n_seed} and nSensitivity = {n_sensitivity} must be nKnowns = {n_knowns} and nUnknowns = {n_unknowns} (scalar variables)"
                ));
            }
            let unknowns = slice(unknowns, n_unknowns, "unknowns[]")?;
            let knowns = slice(knowns, n_knowns, "knowns[]")?;
            let seed = slice(seed, n_seed, "seed[]")?;
            let out = slice_mut(sensitivity, n_sensitivity, "sensitivity[]")?;
            inst.directional_derivative(unknowns, knowns, seed, out)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi3GetAdjointDerivative`: `sensitivity_j = sum_i seed_i d unknown_i / d known_j`,
/// element by element from the directional derivative (no allocation).
#[allow(clippy::too_many_arguments)] // the standard's arguments
pub unsafe fn get_adjoint_derivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: size_t,
    knowns: *const fmi3ValueReference,
    n_knowns: size_t,
    seed: *const fmi3Float64,
    n_seed: size_t,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: size_t,
) -> fmi3Status {
    // SAFETY: as `get_directional_derivative`.
    unsafe {
        guarded::<M, _>(c, Call3::GetAdjointDerivative, |inst, _| {
            if n_seed != n_unknowns || n_sensitivity != n_knowns {
                return Err(format!(
                    "nSeed = {n_seed} and nSensitivity = {n_sensitivity} must be nUnknowns = {n_unknowns} and nKnowns = {n_knowns} (scalar variables)"
                ));
            }
            let unknowns = slice(unknowns, n_unknowns, "unknowns[]")?;
            let knowns = slice(knowns, n_knowns, "knowns[]")?;
            let seed = slice(seed, n_seed, "seed[]")?;
            let out = slice_mut(sensitivity, n_sensitivity, "sensitivity[]")?;
            for (known, value) in knowns.iter().zip(out.iter_mut()) {
                let mut sum = 0.0;
                for (unknown, s) in unknowns.iter().zip(seed) {
                    let mut partial = [0.0];
                    inst.directional_derivative(&[*unknown], &[*known], &[1.0], &mut partial)?;
                    sum += s * partial[0];
                }
                *value = sum;
            }
            if let Some(x) = out.iter().find(|x| !x.is_finite()) {
                return Err(format!("an adjoint derivative is {x}: a seed is not finite"));
            }
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_number_of_variable_dependencies<M: Model>(
    c: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses a NULL or misaligned output.
    unsafe {
        guarded::<M, _>(c, Call3::GetNumberOfVariableDependencies, |_, _| {
            let out = slice_mut(n, 1, "nDependencies")?;
            out[0] = dependencies_of::<M>(vr)?.count();
            Ok(Status::Ok)
        })
    }
}

#[allow(clippy::too_many_arguments)] // the standard's arguments
pub unsafe fn get_variable_dependencies<M: Model>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut size_t,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut size_t,
    dependency_kinds: *mut fmi3DependencyKind,
    n: size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // arrays become slices through `slice_mut`.
    unsafe {
        guarded::<M, _>(c, Call3::GetVariableDependencies, |_, _| {
            let count = dependencies_of::<M>(dependent)?.count();
            if n != count {
                return Err(format!(
                    "nDependencies = {n}, but the variable has {count} (fmi3GetNumberOfVariableDependencies)"
                ));
            }
            let of_dependent = slice_mut(element_indices_of_dependent, n, "elementIndicesOfDependent[]")?;
            let independents = slice_mut(independents, n, "independents[]")?;
            let of_independents = slice_mut(element_indices_of_independents, n, "elementIndicesIndependents[]")?;
            let kinds = slice_mut(dependency_kinds, n, "dependencyKinds[]")?;
            for (i, vr) in dependencies_of::<M>(dependent)?.enumerate() {
                // Scalars: element index 0; no structure claimed (fmi3Dependent).
                of_dependent[i] = 0;
                independents[i] = vr;
                of_independents[i] = 0;
                kinds[i] = fmi3Dependent;
            }
            Ok(Status::Ok)
        })
    }
}

/// The knowns an output or state derivative depends on, as the
/// ModelStructure lists them (an output that is a state is not a function of itself).
fn dependencies_of<M: Model>(vr: u32) -> Result<impl Iterator<Item = u32>, Failure> {
    let table = M::variables();
    let var = table
        .get(vr as usize)
        .ok_or_else(|| format!("unknown value reference {vr}"))?;
    if var.causality != crate::Causality::Output && var.derivative_of.is_none() {
        return Err(format!(
            "{} (value reference {vr}) is neither an output nor a state derivative: it has no dependencies to report",
            var.name
        ));
    }
    let own = var.derivative_of.is_some();
    Ok(var
        .depends_on
        .iter()
        .map(move |name| table.iter().position(|w| w.name == *name).expect("checked") as u32)
        .filter(move |&d| own || d != vr))
}

pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses NULL or misaligned outputs.
    unsafe {
        guarded::<M, _>(c, Call3::UpdateDiscreteStates, |inst, _| {
            let outs = [
                slice_mut(discrete_states_need_update, 1, "discreteStatesNeedUpdate")?,
                slice_mut(terminate_simulation, 1, "terminateSimulation")?,
                slice_mut(nominals_changed, 1, "nominalsOfContinuousStatesChanged")?,
                slice_mut(values_changed, 1, "valuesOfContinuousStatesChanged")?,
                slice_mut(next_event_time_defined, 1, "nextEventTimeDefined")?,
            ];
            let time = slice_mut(next_event_time, 1, "nextEventTime")?;
            let answer = inst.discrete_update()?;
            let flags = [
                answer.new_discrete_states_needed,
                answer.terminate_simulation,
                answer.nominals_of_continuous_states_changed,
                answer.values_of_continuous_states_changed,
                answer.next_event_time.is_some(),
            ];
            for (out, flag) in outs.into_iter().zip(flags) {
                out[0] = flag;
            }
            time[0] = answer.next_event_time.unwrap_or(0.0);
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    _no_set_fmu_state_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses NULL or misaligned flags.
    unsafe {
        guarded::<M, _>(c, Call3::CompletedIntegratorStep, |inst, _| {
            let enter = slice_mut(enter_event_mode, 1, "enterEventMode")?;
            let terminate = slice_mut(terminate_simulation, 1, "terminateSimulation")?;
            let (event, stop) = inst.completed_integrator_step()?;
            enter[0] = event;
            terminate[0] = stop;
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_count<M: Model>(c: fmi3Instance, call: Call3, n: *mut size_t) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses a NULL or misaligned output.
    unsafe {
        guarded::<M, _>(c, call, |inst, _| {
            let out = slice_mut(n, 1, "the count")?;
            out[0] = match call {
                Call3::GetNumberOfContinuousStates => inst.number_of_states(),
                _ => inst.number_of_event_indicators(),
            };
            Ok(Status::Ok)
        })
    }
}

pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // arrays become slices through `slice`/`slice_mut`.
    unsafe {
        guarded::<M, _>(c, Call3::GetOutputDerivatives, |inst, _| {
            scalars(nvr, n_values)?;
            let vrs = slice(vr, nvr, "valueReferences[]")?;
            let orders = slice(orders, nvr, "orders[]")?;
            let out = slice_mut(values, n_values, "values[]")?;
            inst.get_real_output_derivatives(vrs, orders, out)?;
            Ok(Status::Ok)
        })
    }
}

#[allow(clippy::too_many_arguments)] // the standard's arguments
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_point: fmi3Float64,
    step: fmi3Float64,
    _no_set_fmu_state_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours;
    // `slice_mut` refuses NULL or misaligned outputs.
    unsafe {
        guarded::<M, _>(c, Call3::DoStep, |inst, _| {
            let outs = [
                slice_mut(event_handling_needed, 1, "eventHandlingNeeded")?,
                slice_mut(terminate_simulation, 1, "terminateSimulation")?,
                slice_mut(early_return, 1, "earlyReturn")?,
            ];
            let last = slice_mut(last_successful_time, 1, "lastSuccessfulTime")?;
            inst.trace(|| {
                format!("fmi3DoStep: currentCommunicationPoint = {current_point}, communicationStepSize = {step}")
            });
            let status = inst.do_step(current_point, step)?;
            for out in outs {
                out[0] = false;
            }
            last[0] = inst.model().time();
            Ok(status)
        })
    }
}

/// `fmi3GetIntervalDecimal` and the other clock functions: this FMU has
/// no clocks, so only an empty call succeeds.
pub unsafe fn no_clocks<M: Model>(
    c: fmi3Instance,
    call: Call3,
    vr: *const fmi3ValueReference,
    nvr: size_t,
) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours; the
    // array becomes a slice through `slice`.
    unsafe {
        guarded::<M, _>(c, call, |_, _| match slice(vr, nvr, "valueReferences[]")?.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(format!("value reference {vr} is not a clock: this FMU has no clocks")),
        })
    }
}

/// `fmi3ActivateModelPartition`: Scheduled Execution only, which no
/// instance of this framework is.
pub unsafe fn no_scheduled_execution<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: `guarded` uses `c` only if it is a live component of ours.
    unsafe {
        guarded::<M, _>(c, Call3::ActivateModelPartition, |_, _| {
            Err("this FMU offers no Scheduled Execution".into())
        })
    }
}
