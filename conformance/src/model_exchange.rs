//! FMI 2.0 Model Exchange, generic over the model: the standard's state
//! table, the interface each function belongs to, bad arguments, the
//! derivatives against the Co-Simulation answer and the Jacobian against
//! finite differences, FMU states, threads. A model without Model Exchange
//! must refuse to be instantiated as one, and its tests check exactly that.
//!
//! As in [`crate::state_table`], the table is data copied from the standard,
//! not from the framework's code.

use crate::importer::{CO_SIMULATION, ERROR, Log, MODEL_EXCHANGE, OK, callbacks, guid, null};
use crate::{Fmu, Roles, Target};
use fmu_framework::ffi::{fmi2EventInfo, fmi2Status};
use fmu_framework::{Causality, Model, State, Type, Variability, capabilities, continuous_states};
use std::collections::BTreeSet;
use std::ptr;

/// FMI 2.0.5, section 3.2.3 "State Machine of Calling Sequence", the table
/// after the state diagram (modelica/fmi-standard, tag v2.0.5,
/// docs/3_2_model_exchange_api.adoc), row by row. Columns:
///
///   start/end, instantiated, Initialization Mode, Event Mode,
///   Continuous-Time Mode, terminated, error, fatal
///
/// `x`: allowed; `.`: not allowed; a digit: allowed if the standard's
/// condition holds:
///   1 a variable with variability != "constant" that has initial = "exact"
///     or "approx" (here: the parameters)
///   2 a variable with causality = "output" or listed under InitialUnknowns
///   3 a variable with variability != "constant" that has initial = "exact",
///     or causality = "input"
///   4 a variable with causality = "input", or causality = "parameter" and
///     variability = "tunable"
///   5 a variable with causality = "input" and variability = "continuous"
///     (and a continuous-time state: these models' states are outputs,
///     which nothing sets but fmi2SetContinuousStates)
///   7 always, but retrieved values are usable for debugging only
///   8 only for a pure discrete-time FMU (one without continuous states)
const TABLE: &[(&str, &str)] = &[
    ("fmi2GetTypesPlatform", "x x x x x x x ."),
    ("fmi2GetVersion", "x x x x x x x ."),
    ("fmi2SetDebugLogging", ". x x x x x x ."),
    ("fmi2Instantiate", "x . . . . . . ."),
    ("fmi2FreeInstance", ". x x x x x x ."),
    ("fmi2SetupExperiment", ". x . . . . . ."),
    ("fmi2EnterInitializationMode", ". x . . . . . ."),
    ("fmi2ExitInitializationMode", ". . x . . . . ."),
    ("fmi2Terminate", ". . . x x . . ."),
    ("fmi2Reset", ". x x x x x x ."),
    ("fmi2GetReal", ". . 2 x x x 7 ."),
    ("fmi2GetInteger", ". . 2 x x x 7 ."),
    ("fmi2GetBoolean", ". . 2 x x x 7 ."),
    ("fmi2GetString", ". . 2 x x x 7 ."),
    ("fmi2SetReal", ". 1 3 4 5 . . ."),
    ("fmi2SetInteger", ". 1 3 4 . . . ."),
    ("fmi2SetBoolean", ". 1 3 4 . . . ."),
    ("fmi2SetString", ". 1 3 4 . . . ."),
    ("fmi2GetFMUstate", ". x x x x x 7 ."),
    ("fmi2SetFMUstate", ". x x x x x x ."),
    ("fmi2FreeFMUstate", ". x x x x x x ."),
    ("fmi2SerializedFMUstateSize", ". x x x x x x ."),
    ("fmi2SerializeFMUstate", ". x x x x x x ."),
    ("fmi2DeSerializeFMUstate", ". x x x x x x ."),
    ("fmi2GetDirectionalDerivative", ". . x x x x 7 ."),
    ("fmi2EnterEventMode", ". . . x x . . ."),
    ("fmi2NewDiscreteStates", ". . . x . . . ."),
    ("fmi2EnterContinuousTimeMode", ". . . x . . . ."),
    ("fmi2CompletedIntegratorStep", ". . . . x . . ."),
    ("fmi2SetTime", ". . . 8 x . . ."),
    ("fmi2SetContinuousStates", ". . . . x . . ."),
    ("fmi2GetEventIndicators", ". . x x x x 7 ."),
    ("fmi2GetContinuousStates", ". . x x x x 7 ."),
    ("fmi2GetDerivatives", ". . x x x x 7 ."),
    ("fmi2GetNominalsOfContinuousStates", ". x x x x x 7 ."),
];

/// The functions of the table (for the list of exported functions).
pub(crate) fn table_functions() -> BTreeSet<String> {
    TABLE.iter().map(|(name, _)| name.to_string()).collect()
}

/// The Model Exchange states the suite drives an instance into (fatal is
/// unreachable: the framework never returns fmi2Fatal).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeReached {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
}

impl MeReached {
    pub const ALL: [MeReached; 6] = [
        MeReached::Instantiated,
        MeReached::InitializationMode,
        MeReached::EventMode,
        MeReached::ContinuousTimeMode,
        MeReached::Terminated,
        MeReached::Error,
    ];

    fn column(self) -> usize {
        match self {
            MeReached::Instantiated => 1,
            MeReached::InitializationMode => 2,
            MeReached::EventMode => 3,
            MeReached::ContinuousTimeMode => 4,
            MeReached::Terminated => 5,
            MeReached::Error => 6,
        }
    }
}

/// One state per derivative row (the table's check): counted without
/// pairing them by name, since integrators call this per stage.
fn n_states<T: Target>() -> usize {
    T::M::variables().iter().filter(|v| v.derivative_of.is_some()).count()
}

fn has_model_exchange<T: Target>() -> bool {
    capabilities::<T::M>().model_exchange
}

fn allowed<T: Target>(function: &str, state: MeReached) -> bool {
    let (_, row) = TABLE
        .iter()
        .find(|(name, _)| *name == function)
        .unwrap_or_else(|| panic!("{function} is not in the table"));
    let cells: Vec<&str> = row.split(' ').collect();
    assert_eq!(cells.len(), 8, "{function}: eight columns");
    match cells[state.column()] {
        "." => false,
        "8" => n_states::<T>() == 0,
        _ => true,
    }
}

/// The time `me_driven_to` leaves a stepping instance at.
const DRIVEN_TIME: f64 = 0.01;

/// A fresh Model Exchange instance driven into `state` by the standard's
/// calls, with values worth comparing: an input away from its start and,
/// once in Continuous-Time Mode, a time and states an integrator would set.
/// A Model Exchange instance with `inputs` set and `config`'s values,
/// initialized, after its first event, in Continuous-Time Mode.
pub fn me_ready_in<T: Target>(config: &fmu_framework::Configuration, inputs: &[(u32, f64)]) -> Fmu<T> {
    let fmu = Fmu::<T>::instantiate_as("me", MODEL_EXCHANGE);
    ready_in(&fmu, config, inputs);
    new_discrete_states(&fmu);
    assert_eq!(unsafe { (fmu.api().fmi2EnterContinuousTimeMode)(fmu.c) }, OK);
    fmu
}

/// Sets `inputs` and `config`'s values and initializes `fmu`.
fn ready_in<T: Target>(fmu: &Fmu<T>, config: &fmu_framework::Configuration, inputs: &[(u32, f64)]) {
    for &(vr, x) in inputs {
        assert_eq!(fmu.set_vr(vr, x), OK);
    }
    fmu.initialize_in(config);
}

pub fn me_driven_to<T: Target>(state: MeReached) -> Fmu<T> {
    me_driven_in::<T>(&crate::configurations::DEFAULT, state)
}

/// [`me_driven_to`] with `config`'s values.
pub fn me_driven_in<T: Target>(config: &fmu_framework::Configuration, state: MeReached) -> Fmu<T> {
    let roles = Roles::of::<T>();
    let fmu = Fmu::<T>::instantiate_as("driven", MODEL_EXCHANGE);
    let api = fmu.api();
    assert_eq!(fmu.set_vr(roles.input, roles.other_value(roles.input)), OK);
    if state == MeReached::Instantiated {
        return fmu;
    }
    assert_eq!(unsafe { (api.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    fmu.configure(config);
    assert_eq!(unsafe { (api.fmi2EnterInitializationMode)(fmu.c) }, OK);
    if state == MeReached::InitializationMode {
        return fmu;
    }
    assert_eq!(unsafe { (api.fmi2ExitInitializationMode)(fmu.c) }, OK);
    new_discrete_states(&fmu);
    if state != MeReached::EventMode {
        assert_eq!(unsafe { (api.fmi2EnterContinuousTimeMode)(fmu.c) }, OK);
        set_time(&fmu, DRIVEN_TIME);
        let x: Vec<f64> = states(&fmu)
            .iter()
            .zip(nominals::<T>())
            .map(|(x, n)| x + 1e-3 * n)
            .collect();
        set_states(&fmu, &x);
    }
    match state {
        MeReached::Terminated => assert_eq!(unsafe { (api.fmi2Terminate)(fmu.c) }, OK),
        MeReached::Error => assert_eq!(fmu.set_vr(roles.parameter, roles.other_value(roles.parameter)), ERROR),
        _ => {}
    }
    fmu.log.clear();
    fmu
}

fn nominals<T: Target>() -> Vec<f64> {
    let table = T::M::variables();
    continuous_states::<T::M>()
        .iter()
        .map(|&(s, _)| table[s as usize].state.expect("a state").nominal)
        .collect()
}

pub fn states<T: Target>(fmu: &Fmu<T>) -> Vec<f64> {
    let mut x = vec![f64::NAN; n_states::<T>()];
    let status = unsafe { (fmu.api().fmi2GetContinuousStates)(fmu.c, x.as_mut_ptr(), x.len()) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
    x
}

pub fn set_states<T: Target>(fmu: &Fmu<T>, x: &[f64]) {
    let status = unsafe { (fmu.api().fmi2SetContinuousStates)(fmu.c, x.as_ptr(), x.len()) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
}

pub fn set_time<T: Target>(fmu: &Fmu<T>, t: f64) {
    assert_eq!(
        unsafe { (fmu.api().fmi2SetTime)(fmu.c, t) },
        OK,
        "{:?}",
        fmu.log.messages()
    );
}

pub fn derivatives<T: Target>(fmu: &Fmu<T>) -> Vec<f64> {
    let mut dx = vec![f64::NAN; n_states::<T>()];
    let status = unsafe { (fmu.api().fmi2GetDerivatives)(fmu.c, dx.as_mut_ptr(), dx.len()) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
    dx
}

fn empty_event_info() -> fmi2EventInfo {
    fmi2EventInfo {
        newDiscreteStatesNeeded: -1,
        terminateSimulation: -1,
        nominalsOfContinuousStatesChanged: -1,
        valuesOfContinuousStatesChanged: -1,
        nextEventTimeDefined: -1,
        nextEventTime: f64::NAN,
    }
}

/// fmi2NewDiscreteStates until no new iteration is needed: the next time
/// event, if any.
pub fn new_discrete_states<T: Target>(fmu: &Fmu<T>) -> Option<f64> {
    event_update(fmu).0
}

/// fmi2NewDiscreteStates: the next time event, if any, and whether the
/// continuous states changed.
pub fn event_update<T: Target>(fmu: &Fmu<T>) -> (Option<f64>, bool) {
    let mut info = empty_event_info();
    assert_eq!(
        unsafe { (fmu.api().fmi2NewDiscreteStates)(fmu.c, &mut info) },
        OK,
        "{:?}",
        fmu.log.messages()
    );
    assert_eq!(info.newDiscreteStatesNeeded, 0, "nothing iterates at these events");
    assert_eq!(info.terminateSimulation, 0);
    assert_eq!(info.nominalsOfContinuousStatesChanged, 0);
    assert!(matches!(info.valuesOfContinuousStatesChanged, 0 | 1));
    assert!(matches!(info.nextEventTimeDefined, 0 | 1));
    (
        (info.nextEventTimeDefined == 1).then_some(info.nextEventTime),
        info.valuesOfContinuousStatesChanged == 1,
    )
}

fn n_indicators<T: Target>() -> usize {
    T::M::MODEL_EXCHANGE.map_or(0, |me| me.event_indicators.len())
}

pub fn event_indicators<T: Target>(fmu: &Fmu<T>) -> Vec<f64> {
    let mut z = vec![f64::NAN; n_indicators::<T>()];
    let status = unsafe { (fmu.api().fmi2GetEventIndicators)(fmu.c, z.as_mut_ptr(), z.len()) };
    assert_eq!(status, OK, "{:?}", fmu.log.messages());
    z
}

/// Whether an indicator changed sign between `a` and `b` (FMI 2.0: the
/// domains `z > 0` and `z <= 0`).
fn crossed(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).any(|(x, y)| (*x > 0.0) != (*y > 0.0))
}

/// Calls `function` on `fmu` with arguments that meet the table's condition
/// for the state, so that only the state can refuse it.
fn call<T: Target>(function: &str, fmu: &Fmu<T>, state: MeReached) -> fmi2Status {
    let roles = Roles::of::<T>();
    let api = fmu.api();
    let c = fmu.c;
    let n = n_states::<T>();
    let mut array = vec![0.0; n];
    unsafe {
        match function {
            "fmi2EnterEventMode" => (api.fmi2EnterEventMode)(c),
            "fmi2EnterContinuousTimeMode" => (api.fmi2EnterContinuousTimeMode)(c),
            "fmi2NewDiscreteStates" => {
                let mut info = empty_event_info();
                (api.fmi2NewDiscreteStates)(c, &mut info)
            }
            "fmi2CompletedIntegratorStep" => {
                let (mut enter, mut terminate) = (-1, -1);
                (api.fmi2CompletedIntegratorStep)(c, 1, &mut enter, &mut terminate)
            }
            "fmi2SetTime" => (api.fmi2SetTime)(c, 2.0 * DRIVEN_TIME),
            "fmi2SetContinuousStates" => {
                let x = nominals::<T>();
                (api.fmi2SetContinuousStates)(c, x.as_ptr(), n)
            }
            "fmi2GetEventIndicators" => {
                let mut z = vec![0.0; n_indicators::<T>()];
                (api.fmi2GetEventIndicators)(c, z.as_mut_ptr(), z.len())
            }
            "fmi2GetContinuousStates" => (api.fmi2GetContinuousStates)(c, array.as_mut_ptr(), n),
            "fmi2GetDerivatives" => (api.fmi2GetDerivatives)(c, array.as_mut_ptr(), n),
            "fmi2GetNominalsOfContinuousStates" => (api.fmi2GetNominalsOfContinuousStates)(c, array.as_mut_ptr(), n),
            // 1 and 3: a parameter before initialization; 4: an input; 5: a
            // continuous input.
            "fmi2SetReal" => {
                let vr = match state {
                    MeReached::Instantiated | MeReached::InitializationMode => roles.parameter,
                    MeReached::ContinuousTimeMode => roles.continuous_input.expect("a continuous input"),
                    _ => roles.input,
                };
                let value = roles.other_value(vr);
                (api.fmi2SetReal)(c, &vr, 1, &value)
            }
            // The common functions take the same arguments in both interfaces.
            common => crate::state_table::call(common, fmu, crate::Reached::StepComplete),
        }
    }
}

/// What an allowed call answers when it is refused for a reason other than
/// the state: directional derivatives by a model that does not claim them.
fn refused_even_when_allowed<T: Target>(function: &str) -> Option<&'static str> {
    match function {
        "fmi2GetDirectionalDerivative" if !capabilities::<T::M>().provides_directional_derivative => {
            Some("providesDirectionalDerivative = false")
        }
        _ => None,
    }
}

/// Instantiating as Model Exchange works exactly when the description offers
/// it; any other fmuType is refused with a message.
pub fn instantiation_as_each_interface<T: Target>() {
    let description = fmu_framework::xml::model_description::<T::M>().expect("renders");
    assert_eq!(description.contains("<ModelExchange "), has_model_exchange::<T>());
    assert!(description.contains("<CoSimulation "));
    for (fmu_type, works, why) in [
        (MODEL_EXCHANGE, has_model_exchange::<T>(), "Co-Simulation only"),
        (CO_SIMULATION, true, ""),
        (2, false, "fmuType = 2 is not an fmi2Type"),
        (-1, false, "fmuType = -1 is not an fmi2Type"),
    ] {
        let log = Box::new(Log::default());
        let functions = callbacks(&log);
        let name = crate::importer::c("typed");
        let c = unsafe {
            (T::API.fmi2Instantiate)(name.as_ptr(), fmu_type, guid::<T>().as_ptr(), null(), &functions, 0, 0)
        };
        assert_eq!(!c.is_null(), works, "fmuType {fmu_type}: {:?}", log.messages());
        if works {
            unsafe { (T::API.fmi2FreeInstance)(c) };
        } else {
            assert!(log.last().contains(why), "fmuType {fmu_type}: {:?}", log.messages());
        }
    }
}

pub fn every_call_in_every_reachable_me_state<T: Target>() {
    if !has_model_exchange::<T>() {
        return instantiation_as_each_interface::<T>();
    }
    let mut checked = 0;
    for &(function, _) in TABLE {
        if matches!(
            function,
            "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance"
        ) {
            continue; // no instance: the Co-Simulation table's tests
        }
        for state in MeReached::ALL {
            let fmu = me_driven_to::<T>(state);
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
            if allowed::<T>(function, state) {
                match refused_even_when_allowed::<T>(function) {
                    None => {
                        assert_eq!(status, OK, "{function} in {state:?} is allowed: {log:?}");
                        assert!(errors.is_empty(), "{function} in {state:?}: {errors:?}");
                    }
                    Some(why) => {
                        assert_eq!(status, ERROR, "{function} in {state:?}");
                        assert!(
                            errors.iter().any(|m| m.contains(why)),
                            "{function} in {state:?}: {errors:?}"
                        );
                        assert_eq!(fmu.values(), before, "{function} in {state:?} changed values");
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
                assert_eq!(fmu.fmi_state_byte(), State::Error as u8, "{function} in {state:?}");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 31 * MeReached::ALL.len());
    // Event Mode and Continuous-Time Mode are left and entered as the state
    // diagram draws them.
    let fmu = me_driven_to::<T>(MeReached::ContinuousTimeMode);
    let api = fmu.api();
    assert_eq!(unsafe { (api.fmi2EnterEventMode)(fmu.c) }, OK);
    assert_eq!(fmu.fmi_state_byte(), State::EventMode as u8);
    assert_eq!(
        unsafe { (api.fmi2EnterEventMode)(fmu.c) },
        OK,
        "allowed in Event Mode too"
    );
    new_discrete_states(&fmu);
    assert_eq!(unsafe { (api.fmi2EnterContinuousTimeMode)(fmu.c) }, OK);
    assert_eq!(fmu.fmi_state_byte(), State::ContinuousTimeMode as u8);
    assert_eq!(unsafe { (api.fmi2Reset)(fmu.c) }, OK);
    assert_eq!(fmu.fmi_state_byte(), State::Instantiated as u8);
    refused_on_the_other_interface::<T>(MODEL_EXCHANGE);
}

/// The other interface's functions on an instance of `fmu_type`: refused,
/// named as the other interface's, nothing changed.
pub fn refused_on_the_other_interface<T: Target>(fmu_type: i32) {
    if fmu_type == MODEL_EXCHANGE && !has_model_exchange::<T>() {
        return;
    }
    let (others, interface): (&[&str], &str) = if fmu_type == MODEL_EXCHANGE {
        (
            &[
                "fmi2SetRealInputDerivatives",
                "fmi2GetRealOutputDerivatives",
                "fmi2DoStep",
                "fmi2CancelStep",
                "fmi2GetStatus",
                "fmi2GetRealStatus",
                "fmi2GetIntegerStatus",
                "fmi2GetBooleanStatus",
                "fmi2GetStringStatus",
            ],
            "a Co-Simulation function",
        )
    } else {
        (
            &[
                "fmi2EnterEventMode",
                "fmi2NewDiscreteStates",
                "fmi2EnterContinuousTimeMode",
                "fmi2CompletedIntegratorStep",
                "fmi2SetTime",
                "fmi2SetContinuousStates",
                "fmi2GetEventIndicators",
                "fmi2GetContinuousStates",
                "fmi2GetDerivatives",
                "fmi2GetNominalsOfContinuousStates",
            ],
            "a Model Exchange function",
        )
    };
    for &function in others {
        let fmu = if fmu_type == MODEL_EXCHANGE {
            me_driven_to::<T>(MeReached::ContinuousTimeMode)
        } else {
            Fmu::<T>::driven_to(crate::Reached::StepComplete)
        };
        let before = fmu.values();
        let status = if fmu_type == MODEL_EXCHANGE {
            crate::state_table::call(function, &fmu, crate::Reached::StepComplete)
        } else {
            call(function, &fmu, MeReached::ContinuousTimeMode)
        };
        assert_eq!(status, ERROR, "{function} on a fmuType {fmu_type} instance");
        let last = fmu.log.last();
        assert!(
            last.starts_with(&format!("{function}: Illegal call sequence")) && last.contains(interface),
            "{function}: {last}"
        );
        assert_eq!(fmu.values(), before, "{function} changed values");
    }
}

/// Every bad argument of the Model Exchange functions: fmi2Error, a message
/// naming it, nothing changed.
pub fn bad_arguments_are_refused_and_change_nothing<T: Target>() {
    if !has_model_exchange::<T>() {
        return instantiation_as_each_interface::<T>();
    }
    let n = n_states::<T>();
    let ni = n_indicators::<T>();
    let table = T::M::variables();
    let first_state = table[continuous_states::<T::M>()[0].0 as usize].name;
    let good = vec![0.0; n];
    let mut nan = good.clone();
    nan[0] = f64::NAN;
    let mut inf = good.clone();
    inf[n - 1] = f64::INFINITY;
    let last_state = table[continuous_states::<T::M>()[n - 1].0 as usize].name;
    type Case<T> = (&'static str, String, Box<dyn Fn(&Fmu<T>) -> fmi2Status>);
    let cases: Vec<Case<T>> = vec![
        (
            "time NaN",
            "time = NaN is not finite".into(),
            Box::new(|f| unsafe { (f.api().fmi2SetTime)(f.c, f64::NAN) }),
        ),
        (
            "time inf",
            "time = inf is not finite".into(),
            Box::new(|f| unsafe { (f.api().fmi2SetTime)(f.c, f64::INFINITY) }),
        ),
        (
            "time before start",
            "before the start time".into(),
            Box::new(|f| unsafe { (f.api().fmi2SetTime)(f.c, -1.0) }),
        ),
        (
            "NaN state",
            format!("state {first_state} = NaN is not finite"),
            Box::new(move |f| unsafe { (f.api().fmi2SetContinuousStates)(f.c, nan.as_ptr(), n) }),
        ),
        (
            "infinite state",
            format!("state {last_state} = inf is not finite"),
            Box::new(move |f| unsafe { (f.api().fmi2SetContinuousStates)(f.c, inf.as_ptr(), n) }),
        ),
        (
            "too few states",
            format!("nx = {}, but this FMU has {n} continuous states", n - 1),
            Box::new({
                let good = good.clone();
                move |f| unsafe { (f.api().fmi2SetContinuousStates)(f.c, good.as_ptr(), n - 1) }
            }),
        ),
        (
            "NULL states",
            "x[] is NULL".into(),
            Box::new(move |f| unsafe { (f.api().fmi2SetContinuousStates)(f.c, ptr::null(), n) }),
        ),
        (
            "too many derivatives",
            format!("nx = {}, but this FMU has {n} continuous states", n + 1),
            Box::new(move |f| {
                let mut dx = vec![0.0; n + 1];
                unsafe { (f.api().fmi2GetDerivatives)(f.c, dx.as_mut_ptr(), n + 1) }
            }),
        ),
        (
            "NULL derivatives",
            "derivatives[] is NULL".into(),
            Box::new(move |f| unsafe { (f.api().fmi2GetDerivatives)(f.c, ptr::null_mut(), n) }),
        ),
        (
            "wrong nx of states",
            format!("nx = 0, but this FMU has {n} continuous states"),
            Box::new(|f| unsafe { (f.api().fmi2GetContinuousStates)(f.c, ptr::null_mut(), 0) }),
        ),
        (
            "wrong nx of nominals",
            format!("nx = {}, but this FMU has {n} continuous states", n + 2),
            Box::new(move |f| {
                let mut x = vec![0.0; n + 2];
                unsafe { (f.api().fmi2GetNominalsOfContinuousStates)(f.c, x.as_mut_ptr(), n + 2) }
            }),
        ),
        (
            "wrong ni of event indicators",
            format!("ni = {}, but this FMU has {ni} event indicators", ni + 2),
            Box::new(move |f| {
                let mut z = vec![0.0; ni + 2];
                unsafe { (f.api().fmi2GetEventIndicators)(f.c, z.as_mut_ptr(), ni + 2) }
            }),
        ),
        (
            "NULL flags",
            "enterEventMode is NULL".into(),
            Box::new(|f| {
                let mut terminate = 0;
                unsafe { (f.api().fmi2CompletedIntegratorStep)(f.c, 1, ptr::null_mut(), &mut terminate) }
            }),
        ),
        (
            "discrete input in Continuous-Time Mode",
            "can only be set in Event Mode".into(),
            Box::new(|f| {
                let roles = Roles::of::<T>();
                let discrete = T::M::variables()
                    .iter()
                    .position(|v| v.causality == Causality::Input && v.variability == Variability::Discrete);
                let vr = discrete.map_or(roles.input, |i| i as u32);
                if discrete.is_none() {
                    // No discrete input: an output, which is never settable.
                    return f.set_vr(roles.output, 1.0);
                }
                f.set_vr(vr, roles.other_value(vr))
            }),
        ),
    ];
    for (what, why, bad) in cases {
        let fmu = me_driven_to::<T>(MeReached::ContinuousTimeMode);
        let before = fmu.values();
        assert_eq!(bad(&fmu), ERROR, "{what}");
        let last = fmu.log.last();
        let has_discrete = T::M::variables()
            .iter()
            .any(|v| v.causality == Causality::Input && v.variability == Variability::Discrete);
        if what.starts_with("discrete") && !has_discrete {
            assert!(last.contains("cannot be set"), "{what}: {last}");
        } else {
            assert!(last.contains(&why), "{what}: \"{last}\" must say \"{why}\"");
        }
        assert_eq!(fmu.values(), before, "{what} changed values");
    }
    // NewDiscreteStates with a NULL fmi2EventInfo, in Event Mode.
    let fmu = me_driven_to::<T>(MeReached::EventMode);
    let before = fmu.values();
    assert_eq!(
        unsafe { (fmu.api().fmi2NewDiscreteStates)(fmu.c, ptr::null_mut()) },
        ERROR
    );
    assert!(fmu.log.last().contains("fmi2EventInfo is NULL"), "{}", fmu.log.last());
    assert_eq!(fmu.values(), before);
}

/// Classical Runge-Kutta (RK4) over the instance's derivatives, from `t0`
/// to `t_end` with steps of at most `h`, stepping onto every time event and
/// handling it as an importer does; a step across which an event indicator
/// changes sign is cut back, by bisection of its length to 1e-14 s, to
/// where it first does (the state event), which is handled likewise.
/// Returns the states at `t_end` and the number of state events.
pub fn rk4<T: Target>(fmu: &Fmu<T>, t0: f64, t_end: f64, h: f64, mut next_event: Option<f64>) -> (Vec<f64>, usize) {
    let api = fmu.api();
    let mut t = t0;
    let mut x = states(fmu);
    let f = |t: f64, x: &[f64]| {
        set_time(fmu, t);
        set_states(fmu, x);
        derivatives(fmu)
    };
    let axpy = |x: &[f64], a: f64, k: &[f64]| -> Vec<f64> { x.iter().zip(k).map(|(x, k)| x + a * k).collect() };
    let step = |t: f64, x: &[f64], dt: f64| -> Vec<f64> {
        let k1 = f(t, x);
        let k2 = f(t + 0.5 * dt, &axpy(x, 0.5 * dt, &k1));
        let k3 = f(t + 0.5 * dt, &axpy(x, 0.5 * dt, &k2));
        let k4 = f(t + dt, &axpy(x, dt, &k3));
        (0..x.len())
            .map(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect()
    };
    // The indicators where the step ends.
    let indicators_after = |t: f64, x: &[f64]| {
        set_time(fmu, t);
        set_states(fmu, x);
        event_indicators(fmu)
    };
    let mut before = event_indicators(fmu);
    let mut state_events = 0;
    while t < t_end {
        let target = next_event.map_or(t_end, |e| e.min(t_end));
        let last = t + h >= target;
        let mut dt = if last { target - t } else { h };
        let mut end = step(t, &x, dt);
        let mut after = indicators_after(t + dt, &end);
        let state_event = crossed(&before, &after);
        if state_event {
            // The shortest step whose end has crossed, to 1e-14 s.
            let (mut lo, mut hi) = (0.0, dt);
            while hi - lo > 1e-14 {
                let mid = 0.5 * (lo + hi);
                let probe = step(t, &x, mid);
                let z = indicators_after(t + mid, &probe);
                if crossed(&before, &z) {
                    (hi, end, after) = (mid, probe, z);
                } else {
                    lo = mid;
                }
            }
            dt = hi;
        }
        x = end;
        t = if last && !state_event { target } else { t + dt };
        set_time(fmu, t);
        set_states(fmu, &x);
        let (mut enter, mut terminate) = (-1, -1);
        assert_eq!(
            unsafe { (api.fmi2CompletedIntegratorStep)(fmu.c, 1, &mut enter, &mut terminate) },
            OK
        );
        assert_eq!((enter, terminate), (0, 0), "no step events, no termination");
        if next_event == Some(t) || state_event {
            assert_eq!(unsafe { (api.fmi2EnterEventMode)(fmu.c) }, OK);
            let (following, changed) = event_update(fmu);
            assert!(
                following.is_none_or(|e| e > t),
                "the next event {following:?} is after {t}"
            );
            if next_event == Some(t) {
                next_event = following;
            }
            if changed {
                x = states(fmu);
            }
            state_events += usize::from(state_event);
            assert_eq!(unsafe { (api.fmi2EnterContinuousTimeMode)(fmu.c) }, OK);
            after = event_indicators(fmu);
        }
        before = after;
    }
    (x, state_events)
}

/// The derivatives, integrated by RK4 through fmi2GetDerivatives, land on
/// the exact Co-Simulation answer, in every configuration: both interfaces
/// are the same model, and where a configuration has state events (its
/// event indicators change sign), handling them as an importer does gives
/// Co-Simulation's regime switches.
pub fn derivatives_integrate_to_the_co_simulation_answer<T: Target>() {
    if !has_model_exchange::<T>() {
        return instantiation_as_each_interface::<T>();
    }
    let roles = Roles::of::<T>();
    let inputs: Vec<(u32, f64)> = roles.inputs.iter().map(|&vr| (vr, roles.other_value(vr))).collect();
    for config in crate::configurations::every::<T>() {
        let defaults = config.values.is_empty();
        let horizon = T::M::INFO
            .default_experiment
            .stop_time
            .min(if defaults { 0.5 } else { 0.2 });
        // Co-Simulation, exact at any step (within its longest).
        let cs = Fmu::<T>::instantiate("cs");
        ready_in(&cs, config, &inputs);
        cs.run((horizon / 1e-3).round() as usize, 1e-3);
        let exact: Vec<f64> = continuous_states::<T::M>().iter().map(|&(s, _)| cs.get_vr(s)).collect();
        // Model Exchange, the same inputs.
        let me = Fmu::<T>::instantiate_as("me", MODEL_EXCHANGE);
        ready_in(&me, config, &inputs);
        let first_event = new_discrete_states(&me);
        assert_eq!(unsafe { (me.api().fmi2EnterContinuousTimeMode)(me.c) }, OK);
        // RK4's step: 1e-4 s for the defaults; 1e-5 s in the configurations,
        // whose fastest mode may be an electrical one (a coil's R / L, up to
        // 5e4 1/s here), which RK4 must resolve (|h lambda| < 2.8).
        let h = if defaults { 1e-4 } else { 1e-5 };
        let (x, _) = rk4(&me, 0.0, horizon, h, first_event);
        // Tolerance: RK4's global error at these steps is ~(w h)^4 relative,
        // about 1e-8 for the fastest mechanical mode of these models (w ~ 70
        // rad/s, the wheel-hop of QuarterCarRoad; an end stop's w ~ 200 rad/s
        // at 1e-5 s); the state events are located to 1e-14 s. A wrong
        // coefficient in a derivative, or a switch missed, is of order 1.
        let table = T::M::variables();
        for ((&(s, _), ours), exact) in continuous_states::<T::M>().iter().zip(&x).zip(&exact) {
            let var = &table[s as usize];
            let scale = exact.abs().max(var.state.expect("a state").nominal);
            assert!(
                (ours - exact).abs() <= 1e-7 * scale,
                "{}: {}: RK4 over fmi2GetDerivatives {ours}, fmi2DoStep {exact} at t = {horizon}",
                config.name,
                var.name
            );
        }
    }
}

/// `fmi2GetDirectionalDerivative` with states and inputs as knowns, against
/// central differences through fmi2SetContinuousStates and fmi2SetReal, for
/// every state derivative and output; and the ModelStructure's dependencies
/// are exactly the nonzero ones.
pub fn jacobian_matches_finite_differences<T: Target>() {
    if !has_model_exchange::<T>() {
        return instantiation_as_each_interface::<T>();
    }
    for config in crate::configurations::every::<T>() {
        jacobian_matches_finite_differences_in::<T>(config);
    }
}

fn jacobian_matches_finite_differences_in<T: Target>(config: &fmu_framework::Configuration) {
    let fmu = me_driven_in::<T>(config, MeReached::ContinuousTimeMode);
    let api = fmu.api();
    if !capabilities::<T::M>().provides_directional_derivative {
        let (s, d) = continuous_states::<T::M>()[0];
        let mut out = 0.0;
        assert_eq!(
            unsafe { (api.fmi2GetDirectionalDerivative)(fmu.c, &d, 1, &s, 1, &1.0, &mut out) },
            ERROR
        );
        return;
    }
    let table = T::M::variables();
    let pairs = continuous_states::<T::M>();
    let knowns: Vec<u32> = (0..table.len() as u32)
        .filter(|&i| {
            let v = &table[i as usize];
            v.ty() == Type::Real && (v.state.is_some() || v.causality == Causality::Input)
        })
        .collect();
    let unknowns: Vec<u32> = (0..table.len() as u32)
        .filter(|&i| {
            let v = &table[i as usize];
            v.ty() == Type::Real && (v.causality == Causality::Output || v.derivative_of.is_some())
        })
        .collect();
    let read = |fmu: &Fmu<T>| -> Vec<f64> { unknowns.iter().map(|&u| fmu.get_vr(u)).collect() };
    let x0 = states(&fmu);
    let mut changes = vec![false; unknowns.len()];
    let mut moves = vec![false; unknowns.len()];
    for &k in &knowns {
        let known = &table[k as usize];
        let position = pairs.iter().position(|&(s, _)| s == k);
        let value = match position {
            Some(i) => x0[i],
            None => fmu.get_vr(k),
        };
        let scale = match known.state {
            Some(s) => value.abs().max(s.nominal),
            None => value.abs().max(1.0),
        };
        let dx = 1e-6 * scale;
        let shifted = |delta: f64| -> Vec<f64> {
            let probe = me_driven_in::<T>(config, MeReached::ContinuousTimeMode);
            match position {
                Some(i) => {
                    let mut x = x0.clone();
                    x[i] += delta;
                    set_states(&probe, &x);
                }
                None if known.variability == Variability::Continuous => {
                    assert_eq!(probe.set_vr(k, value + delta), OK);
                }
                None => {
                    // A discrete input changes at an event.
                    assert_eq!(unsafe { (api.fmi2EnterEventMode)(probe.c) }, OK);
                    assert_eq!(probe.set_vr(k, value + delta), OK, "{:?}", probe.log.messages());
                    new_discrete_states(&probe);
                    assert_eq!(unsafe { (api.fmi2EnterContinuousTimeMode)(probe.c) }, OK);
                }
            }
            read(&probe)
        };
        let (plus, minus) = (shifted(dx), shifted(-dx));
        let base = read(&fmu);
        for (j, &u) in unknowns.iter().enumerate() {
            let unknown = &table[u as usize];
            let fd = (plus[j] - minus[j]) / (2.0 * dx);
            let mut dd = f64::NAN;
            let status = unsafe { (api.fmi2GetDirectionalDerivative)(fmu.c, &u, 1, &k, 1, &1.0, &mut dd) };
            assert_eq!(
                status,
                OK,
                "d {} / d {}: {:?}",
                unknown.name,
                known.name,
                fmu.log.messages()
            );
            // Central differences: truncation ~dx^2 (1e-12 relative), and the
            // rounding of the values, 1e3 ulps of the largest over dx.
            let magnitude = [plus[j], minus[j], base[j]].iter().fold(0.0f64, |m, y| m.max(y.abs()));
            let floor = 1e3 * f64::EPSILON * magnitude.max(f64::MIN_POSITIVE) / dx;
            let tolerance = 1e-6 * dd.abs().max(fd.abs()) + floor;
            assert!(
                (dd - fd).abs() <= tolerance,
                "{}: d {} / d {}: fmi2GetDirectionalDerivative {dd}, central difference {fd}",
                config.name,
                unknown.name,
                known.name
            );
            let listed = unknown.depends_on.contains(&known.name) || u == k;
            if !listed {
                assert!(
                    fd.abs() <= floor && dd.abs() <= floor,
                    "{}: {} changes with {} (d = {dd}) but does not list it in its dependencies",
                    config.name,
                    unknown.name,
                    known.name
                );
            } else {
                changes[j] |= fd.abs() > floor;
            }
            moves[j] |= plus[j] != base[j] || minus[j] != base[j];
        }
    }
    // A listed dependency may vanish for some parameter values (a tyre
    // damping of 0), but not all of an unknown's at once, unless the
    // unknown stays as it is whatever moves (opt-in physics switched off,
    // or a regime in which it is constant, whose dependencies are those it
    // has where it moves).
    for (j, &u) in unknowns.iter().enumerate() {
        let unknown = &table[u as usize];
        assert!(
            changes[j] || unknown.depends_on.is_empty() || !moves[j],
            "{}: {} changes with none of the dependencies it lists",
            config.name,
            unknown.name
        );
    }
}

/// An FMU state saved in Continuous-Time Mode restores it, serialized or
/// not; a Co-Simulation instance refuses it and a Model Exchange instance
/// refuses a Co-Simulation one.
pub fn fmu_states_round_trip_and_stay_in_their_interface<T: Target>() {
    if !has_model_exchange::<T>() {
        return instantiation_as_each_interface::<T>();
    }
    let fmu = me_driven_to::<T>(MeReached::ContinuousTimeMode);
    let api = fmu.api();
    let s = fmu.state();
    let bytes = fmu.serialize(s);
    let other = me_driven_to::<T>(MeReached::EventMode);
    let copy = other.deserialize(&bytes).expect("an ME state in an ME instance");
    assert_eq!(unsafe { (api.fmi2SetFMUstate)(other.c, copy) }, OK);
    assert_eq!(other.values(), fmu.values());
    assert_eq!(other.fmi_state_byte(), State::ContinuousTimeMode as u8);
    assert_eq!(states(&other), states(&fmu));
    assert_eq!(derivatives(&other), derivatives(&fmu));
    let cs = Fmu::<T>::driven_to(crate::Reached::StepComplete);
    let cs_bytes = cs.serialize(cs.state());
    let before = cs.values();
    assert_eq!(cs.deserialize(&bytes), Err(ERROR));
    assert!(
        cs.log.last().contains("which a Co-Simulation instance cannot be in"),
        "{}",
        cs.log.last()
    );
    assert_eq!(cs.values(), before);
    let before = fmu.values();
    assert_eq!(fmu.deserialize(&cs_bytes), Err(ERROR));
    assert!(
        fmu.log.last().contains("which a Model Exchange instance cannot be in"),
        "{}",
        fmu.log.last()
    );
    assert_eq!(fmu.values(), before);
}

/// Four instances integrated concurrently on four threads give bit-identical
/// results to the same four integrations one after the other.
pub fn four_threads_equal_four_serial_integrations<T: Target>() {
    if !has_model_exchange::<T>() {
        return instantiation_as_each_interface::<T>();
    }
    let run = |i: usize| -> Vec<u64> {
        let roles = Roles::of::<T>();
        let fmu = Fmu::<T>::instantiate_as("thread", MODEL_EXCHANGE);
        let api = fmu.api();
        if i % 2 == 1 {
            assert_eq!(fmu.set_vr(roles.parameter, roles.other_value(roles.parameter)), OK);
        }
        assert_eq!(
            fmu.set_vr(roles.input, roles.other_value(roles.input) * (1.0 + i as f64)),
            OK
        );
        assert_eq!(unsafe { (api.fmi2SetupExperiment)(fmu.c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { (api.fmi2EnterInitializationMode)(fmu.c) }, OK);
        assert_eq!(unsafe { (api.fmi2ExitInitializationMode)(fmu.c) }, OK);
        let event = new_discrete_states(&fmu);
        assert_eq!(unsafe { (api.fmi2EnterContinuousTimeMode)(fmu.c) }, OK);
        rk4(&fmu, 0.0, 0.05, 1e-4 * (1.0 + i as f64), event)
            .0
            .iter()
            .map(|x| x.to_bits())
            .collect()
    };
    let serial: Vec<Vec<u64>> = (0..4).map(run).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4).map(|i| scope.spawn(move || run(i))).collect();
        handles.into_iter().map(|h| h.join().expect("no panic")).collect()
    });
    assert_eq!(serial, parallel);
}
