//! One FMU instance in safe Rust: the FMI 2.0 Co-Simulation and Model
//! Exchange state machines, every argument check, logging, and FMU states. The C layer ([`super::ffi`])
//! only turns pointers into slices and strings and calls these methods.

use super::variables::{Access, Causality, Type};
use super::xml::Guid;
use super::{Model, Row, Step, continuous_states, event_indicators};
use serde::{Deserialize, Serialize};

/// `fmi2Status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// The states of the FMI 2.0 Co-Simulation (section 4.2.4) and Model
/// Exchange (section 3.2.3) state machines. The Model Exchange ones come
/// last, so that serialized Co-Simulation states keep their numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    EventMode,
    ContinuousTimeMode,
}

/// What an instance was instantiated as (`fmi2Type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl Interface {
    pub fn from_raw(fmu_type: i32) -> Option<Self> {
        match fmu_type {
            0 => Some(Interface::ModelExchange),
            1 => Some(Interface::CoSimulation),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "Model Exchange",
            Interface::CoSimulation => "Co-Simulation",
        }
    }
}

/// What an FMI 3.0 instance adds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Fmi3 {
    /// `eventModeUsed` of fmi3InstantiateCoSimulation.
    event_mode_used: bool,
}

/// What `fmi2NewDiscreteStates` answers (`fmi2EventInfo`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

/// The log categories every model of this framework offers.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusError", "Calls that return fmi2Error, with the reason"),
    ("logStatusWarning", "Calls that return fmi2Warning, with the reason"),
    ("logCalls", "Every FMI call with its arguments (verbose)"),
];
const CATEGORY_ERROR: usize = 0;
const CATEGORY_WARNING: usize = 1;
const CATEGORY_CALLS: usize = 2;

/// The FMI functions that take an instance, for the state table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
}

impl Call {
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }

    /// The interface a call belongs to; None for the common ones.
    pub fn interface(self) -> Option<Interface> {
        match self {
            Call::SetRealInputDerivatives
            | Call::GetRealOutputDerivatives
            | Call::DoStep
            | Call::CancelStep
            | Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => Some(Interface::CoSimulation),
            Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetDerivatives
            | Call::GetNominalsOfContinuousStates => Some(Interface::ModelExchange),
            _ => None,
        }
    }

    /// The states in which the standard allows the call (the tables at the
    /// end of FMI 2.0 sections 4.2.4 and 3.2.3; an instance's interface
    /// decides which of its calls exist, see [`Call::interface`]). No call
    /// is allowed in Fatal. `has_states`: whether the model has continuous
    /// states (fmi2SetTime in Event Mode is for pure discrete-time FMUs).
    #[inline]
    pub fn allowed_in(self, state: State, has_states: bool) -> bool {
        use State::*;
        let after_instantiation = || {
            matches!(
                state,
                Instantiated
                    | InitializationMode
                    | StepComplete
                    | StepFailed
                    | StepCanceled
                    | Terminated
                    | Error
                    | EventMode
                    | ContinuousTimeMode
            )
        };
        let readable = || {
            matches!(
                state,
                InitializationMode
                    | StepComplete
                    | StepFailed
                    | StepCanceled
                    | Terminated
                    | Error
                    | EventMode
                    | ContinuousTimeMode
            )
        };
        match self {
            Call::SetDebugLogging => after_instantiation() || state == StepInProgress,
            Call::SetupExperiment | Call::EnterInitializationMode => state == Instantiated,
            Call::ExitInitializationMode => state == InitializationMode,
            Call::Terminate => matches!(state, StepComplete | StepFailed | EventMode | ContinuousTimeMode),
            Call::Reset
            | Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => after_instantiation(),
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => readable(),
            Call::GetDirectionalDerivative => readable(),
            Call::SetReal => matches!(
                state,
                Instantiated | InitializationMode | StepComplete | EventMode | ContinuousTimeMode
            ),
            Call::SetInteger | Call::SetBoolean | Call::SetString => {
                matches!(state, Instantiated | InitializationMode | StepComplete | EventMode)
            }
            Call::SetRealInputDerivatives => matches!(state, Instantiated | InitializationMode | StepComplete),
            Call::GetRealOutputDerivatives => {
                matches!(state, StepComplete | StepFailed | StepCanceled | Terminated | Error)
            }
            Call::DoStep => state == StepComplete,
            Call::CancelStep => state == StepInProgress,
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => matches!(state, StepComplete | StepInProgress | StepFailed | Terminated),
            Call::EnterEventMode => matches!(state, EventMode | ContinuousTimeMode),
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => state == EventMode,
            Call::CompletedIntegratorStep | Call::SetContinuousStates => state == ContinuousTimeMode,
            Call::SetTime => state == ContinuousTimeMode || state == EventMode && !has_states,
            Call::GetEventIndicators | Call::GetContinuousStates | Call::GetDerivatives => readable(),
            Call::GetNominalsOfContinuousStates => after_instantiation(),
        }
    }
}

/// A function of one FMI version's API, as the state machine sees it
/// ([`Call`] for FMI 2.0, [`crate::fmi3::Call3`] for FMI 3.0).
pub trait Function: Copy {
    fn name(self) -> &'static str;
    /// The interface the function belongs to; None for the common ones.
    fn interface(self) -> Option<Interface>;
    /// Whether the standard allows the call in `state`.
    fn allowed_in(self, state: State, has_states: bool) -> bool;
}

// Inline: the state machine's check is on every call's path (fmi2DoStep's
// included), and out of line it cost a fifth of the framework's time per step.
impl Function for Call {
    #[inline]
    fn name(self) -> &'static str {
        Call::name(self)
    }
    #[inline]
    fn interface(self) -> Option<Interface> {
        Call::interface(self)
    }
    #[inline]
    fn allowed_in(self, state: State, has_states: bool) -> bool {
        Call::allowed_in(self, state, has_states)
    }
}

/// `fmi2StatusKind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    pub fn from_raw(kind: i32) -> Option<Self> {
        Some(match kind {
            0 => StatusKind::DoStepStatus,
            1 => StatusKind::PendingStatus,
            2 => StatusKind::LastSuccessfulTime,
            3 => StatusKind::Terminated,
            _ => return None,
        })
    }
}

/// Where the importer's log messages go: `(status, category, message)`.
pub type Logger = Box<dyn Fn(Status, &str, &str)>;

/// An FMU state: everything needed to resume bit-identically.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Snapshot<M> {
    state: State,
    start_time: f64,
    stop_time: Option<f64>,
    model: M,
}

/// The serialized form of a [`Snapshot`], with what identifies its model.
#[derive(Serialize, Deserialize)]
struct Serialized<M> {
    format: u32,
    model_identifier: String,
    guid: String,
    snapshot: Snapshot<M>,
}

/// Bump when the serialized layout changes.
const SERIALIZATION_FORMAT: u32 = 1;

/// What a call failed with: the message for the log.
pub type Failure = String;

/// One FMU instance.
pub struct Instance<M: Model> {
    name: String,
    guid: Guid,
    interface: Interface,
    /// Set for an FMI 3.0 instance.
    fmi3: Option<Fmi3>,
    /// Value references of the continuous states and of their derivatives,
    /// in the order of [`continuous_states`] (empty for Co-Simulation).
    states: Vec<u32>,
    derivatives: Vec<u32>,
    /// Value references of the event indicators (empty for Co-Simulation).
    indicators: Vec<u32>,
    logger: Logger,
    categories: [bool; 3],
    state: State,
    start_time: f64,
    stop_time: Option<f64>,
    model: M,
}

/// The communication point an importer passes may differ from the FMU's time
/// by the rounding of its own arithmetic (`t + h` against `n * h`): allow a
/// thousand ulps of the time, far below any meaningful step.
fn same_time(a: f64, b: f64) -> bool {
    // |a| + 1 for the scale: |a| and |b| agree where it matters, and near 0
    // the tolerance stays absolute.
    (a - b).abs() <= 1e3 * f64::EPSILON * (a.abs() + 1.0)
}

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate`'s checks of its arguments.
    pub fn check_instantiation(
        name: &str,
        fmu_type: i32,
        guid: &str,
        expected: &Guid,
        resource_location: Option<&str>,
    ) -> Result<Interface, Failure> {
        let interface = Interface::from_raw(fmu_type).ok_or_else(|| {
            format!(
                "fmi2Instantiate: fmuType = {fmu_type} is not an fmi2Type (0 = fmi2ModelExchange, 1 = fmi2CoSimulation)"
            )
        })?;
        if interface == Interface::ModelExchange && M::MODEL_EXCHANGE.is_none() {
            return Err("fmi2Instantiate: this FMU supports Co-Simulation only, not Model Exchange (fmuType = fmi2ModelExchange)".into());
        }
        let expected = expected.as_str();
        if guid != expected {
            return Err(format!(
                "fmi2Instantiate: GUID \"{guid}\" does not match this FMU's \"{expected}\" (modelDescription.xml and binary differ)"
            ));
        }
        if let Some(uri) = resource_location
            && !is_uri(uri)
        {
            return Err(format!(
                "fmi2Instantiate: fmuResourceLocation \"{uri}\" is not a URI (expected e.g. file:///path/resources)"
            ));
        }
        if name.is_empty() {
            return Err("fmi2Instantiate: instanceName is empty".into());
        }
        Ok(interface)
    }

    /// A new instance in the Instantiated state, every variable at its start value.
    pub fn new(name: &str, guid: Guid, interface: Interface, logger: Logger, logging_on: bool) -> Self {
        let experiment = M::INFO.default_experiment;
        let mut model = M::new();
        model.start(experiment.start_time);
        let (states, derivatives) = match interface {
            Interface::ModelExchange => continuous_states::<M>().into_iter().unzip(),
            Interface::CoSimulation => (Vec::new(), Vec::new()),
        };
        let indicators = match interface {
            Interface::ModelExchange => event_indicators::<M>(),
            Interface::CoSimulation => Vec::new(),
        };
        Self {
            name: name.to_owned(),
            guid,
            interface,
            fmi3: None,
            states,
            derivatives,
            indicators,
            logger,
            categories: [true, true, logging_on],
            state: State::Instantiated,
            start_time: experiment.start_time,
            stop_time: None,
            model,
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    fn log(&self, status: Status, category: usize, message: &str) {
        if self.categories[category] {
            (self.logger)(status, LOG_CATEGORIES[category].0, message);
        }
    }

    /// Logs a trace of a call when `logCalls` is on; `args` is built lazily.
    pub fn trace(&self, args: impl FnOnce() -> String) {
        if self.categories[CATEGORY_CALLS] {
            self.log(Status::Ok, CATEGORY_CALLS, &args());
        }
    }

    /// Runs `body` if `call` is allowed now. A failure is logged with the
    /// call's name and, as the standard says, puts the instance in the Error
    /// state, where getters still answer and Reset or SetFMUstate recover.
    pub fn run<C: Function, T>(
        &mut self,
        call: C,
        body: impl FnOnce(&mut Self) -> Result<T, Failure>,
    ) -> Result<T, Status> {
        if let Some(interface) = call.interface()
            && interface != self.interface
        {
            let message = format!(
                "{}: Illegal call sequence: a {} function, and this instance was instantiated for {}",
                call.name(),
                interface.name(),
                self.interface.name()
            );
            self.fail(&message);
            return Err(Status::Error);
        }
        // (Only Model Exchange asks, and only its instances list states.)
        if !call.allowed_in(self.state, !self.states.is_empty()) {
            let message = format!(
                "{}: Illegal call sequence: not allowed in state {:?}",
                call.name(),
                self.state
            );
            self.fail(&message);
            return Err(Status::Error);
        }
        match body(self) {
            Ok(value) => Ok(value),
            Err(reason) => {
                self.fail(&format!("{}: {reason}", call.name()));
                Err(Status::Error)
            }
        }
    }

    /// Logs an error and enters the Error state (Fatal stays Fatal). An error
    /// reaches the logger whatever fmi2SetDebugLogging switched off: fmi2Error
    /// means that the logger was called with the reason (FMI 2.0 section
    /// 2.1.3), and a run that fails must say why.
    pub fn fail(&mut self, message: &str) {
        (self.logger)(Status::Error, LOG_CATEGORIES[CATEGORY_ERROR].0, message);
        if self.state != State::Fatal {
            // FMI 3.0 has no Error state: an fmi3Error ends in Terminated
            // (section 2.3), from where getters, FMU states and Reset work.
            self.state = if self.fmi3.is_some() {
                State::Terminated
            } else {
                State::Error
            };
        }
    }

    /// This instance follows FMI 3.0 (its error semantics, and for
    /// Co-Simulation whether the importer uses Event Mode).
    pub fn for_fmi3(mut self, event_mode_used: bool) -> Self {
        self.fmi3 = Some(Fmi3 { event_mode_used });
        self
    }

    pub fn is_fmi3(&self) -> bool {
        self.fmi3.is_some()
    }

    pub fn warn(&self, message: &str) {
        self.log(Status::Warning, CATEGORY_WARNING, message);
    }

    fn variable(vr: u32) -> Result<&'static Row<M>, Failure> {
        M::variables()
            .get(vr as usize)
            .ok_or_else(|| format!("unknown value reference {vr}"))
    }

    /// The variable behind `vr`, which must be of type `ty`.
    fn typed(vr: u32, ty: Type) -> Result<&'static Row<M>, Failure> {
        let var = Self::variable(vr)?;
        if var.ty() == ty {
            Ok(var)
        } else {
            Err(format!(
                "{} (value reference {vr}) is {}, not {}",
                var.name,
                article(var.ty().as_str()),
                article(ty.as_str())
            ))
        }
    }

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Result<(), Failure> {
        if categories.is_empty() {
            self.categories = [logging_on; 3];
            return Ok(());
        }
        let mut updated = self.categories;
        for name in categories {
            let index = LOG_CATEGORIES.iter().position(|(c, _)| c == name).ok_or_else(|| {
                let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(c, _)| *c).collect();
                format!("unknown log category \"{name}\" (known: {})", known.join(", "))
            })?;
            updated[index] = logging_on;
        }
        self.categories = updated;
        Ok(())
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<(), Failure> {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return Err(format!(
                "stopTime = {stop} is not finite and >= startTime = {start_time}"
            ));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.model.start(start_time);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Failure> {
        self.model.start(self.start_time);
        self.state = State::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Failure> {
        // A refused call changes nothing, whatever the model's set-up did
        // before a later check refused it (once per run: the copy may allocate).
        let before = self.model.clone();
        let checked = self.model.exit_initialization().and_then(|()| {
            if self.interface == Interface::ModelExchange {
                self.model.enter_model_exchange()?;
            }
            Ok(())
        });
        if let Err(message) = checked {
            self.model = before;
            return Err(message);
        }
        if let Some((name, x)) = self.first_non_finite() {
            self.model = before;
            return Err(not_finite(name, x));
        }
        // FMI 3.0 Co-Simulation: Step Mode (StepComplete) unless the importer
        // asked for Event Mode.
        let event_mode = self.fmi3.is_some_and(|f| f.event_mode_used);
        self.state = match self.interface {
            Interface::CoSimulation if !event_mode => State::StepComplete,
            _ => State::EventMode,
        };
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), Failure> {
        self.state = State::Terminated;
        Ok(())
    }

    /// Back to Instantiated with every variable at its start value.
    pub fn reset(&mut self) -> Result<(), Failure> {
        let experiment = M::INFO.default_experiment;
        self.model = M::new();
        self.start_time = experiment.start_time;
        self.stop_time = None;
        self.model.start(self.start_time);
        self.state = State::Instantiated;
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Failure> {
        for &vr in vrs {
            Self::typed(vr, Type::Real)?;
        }
        let table = M::variables();
        self.model.get_reals(vrs, values);
        // Parameters or inputs beyond the model's numerical range (each finite
        // and accepted on its own) can overflow an output: say so rather than
        // hand out a silent inf or NaN.
        match vrs.iter().zip(values.iter()).find(|(_, x)| !x.is_finite()) {
            Some((&vr, &x)) => Err(not_finite(table[vr as usize].name, x)),
            None => Ok(()),
        }
    }

    /// The first Real variable whose value is not finite (checked once, when
    /// initialization ends).
    fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        M::variables()
            .iter()
            .filter(|v| v.ty() == Type::Real)
            .map(|v| (v.name, v.value(&self.model)))
            .find(|(_, x)| !x.is_finite())
    }

    /// Checks every value first, so that a refused call applies none.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = Self::typed(vr, Type::Real)?;
            self.check_settable(vr, var)?;
            var.validity.check(value).map_err(|why| {
                format!(
                    "{} = {value} refused: {why} (value reference {vr}); the value was not applied",
                    var.name
                )
            })?;
        }
        // A second pass rather than a list of the accepted values: no
        // allocation per call.
        let table = M::variables();
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Access::Real { set: Some(set), .. } = table[vr as usize].access {
                set(&mut self.model, value);
            }
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Failure> {
        for &vr in vrs {
            Self::typed(vr, Type::Integer)?;
        }
        let table = M::variables();
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Access::Integer { get, .. } = table[vr as usize].access {
                *value = get(&self.model);
            }
        }
        Ok(())
    }

    /// Checks every value first, so that a refused call applies none.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        for (&vr, &value) in vrs.iter().zip(values) {
            let var = Self::typed(vr, Type::Integer)?;
            self.check_settable(vr, var)?;
            var.validity.check(f64::from(value)).map_err(|why| {
                format!(
                    "{} = {value} refused: {why}, must be {} (value reference {vr}); the value was not applied",
                    var.name,
                    var.validity.describe()
                )
            })?;
        }
        // A second pass rather than a list of the accepted values: no
        // allocation per call.
        let table = M::variables();
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Access::Integer { set: Some(set), .. } = table[vr as usize].access {
                set(&mut self.model, value);
            }
        }
        Ok(())
    }

    fn check_settable(&self, vr: u32, var: &Row<M>) -> Result<(), Failure> {
        let allowed = match self.state {
            State::Instantiated | State::InitializationMode => var.is_settable_before_initialization(),
            State::ContinuousTimeMode => {
                var.causality == Causality::Input && var.variability == super::Variability::Continuous
            }
            _ => var.is_settable_while_stepping(),
        };
        if allowed {
            return Ok(());
        }
        if self.state == State::ContinuousTimeMode && var.causality == Causality::Input {
            return Err(format!(
                "{} (value reference {vr}) is a {} input and can only be set in Event Mode, not in Continuous-Time Mode",
                var.name,
                var.variability.as_str()
            ));
        }
        Err(match var.causality {
            Causality::Output | Causality::CalculatedParameter => format!(
                "{} (value reference {vr}) is {} and cannot be set",
                var.name,
                article(var.causality.as_str())
            ),
            _ => format!(
                "{} (value reference {vr}) is a {} {} and can only be set before fmi2ExitInitializationMode",
                var.name,
                var.variability.as_str(),
                var.causality.as_str()
            ),
        })
    }

    /// For Boolean and String calls: this framework's models have Real and
    /// Integer variables only, so any value reference is of the wrong type.
    pub fn no_variables_of_type(&self, type_name: &str, vrs: &[u32]) -> Result<(), Failure> {
        match vrs.first() {
            None => Ok(()),
            Some(&vr) => Err(match Self::variable(vr) {
                Ok(var) => format!(
                    "{} (value reference {vr}) is {}, not {type_name}",
                    var.name,
                    article(var.ty().as_str())
                ),
                Err(unknown) => unknown,
            }),
        }
    }

    pub fn get_fmu_state(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            start_time: self.start_time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }

    /// Updates a state taken earlier to this one, in place: with a model
    /// whose `clone_from` reuses its storage, no allocation.
    pub fn get_fmu_state_into(&self, snapshot: &mut Snapshot<M>) {
        snapshot.state = self.state;
        snapshot.start_time = self.start_time;
        snapshot.stop_time = self.stop_time;
        snapshot.model.clone_from(&self.model);
    }

    /// Restores a state saved earlier; this also leaves the Error state.
    pub fn set_fmu_state(&mut self, snapshot: &Snapshot<M>) {
        self.state = snapshot.state;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.model.clone_from(&snapshot.model);
    }

    pub fn serialize(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, Failure> {
        let wrapped = Serialized {
            format: SERIALIZATION_FORMAT,
            model_identifier: M::INFO.model_identifier.to_owned(),
            guid: self.guid.as_str().to_owned(),
            snapshot: snapshot.clone(),
        };
        postcard::to_allocvec(&wrapped).map_err(|e| format!("cannot serialize the FMU state: {e}"))
    }

    /// Decodes and checks a serialized state: its model and GUID, its FMI
    /// state, and every value against the variable table.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, Failure> {
        let (wrapped, rest): (Serialized<M>, _) =
            postcard::take_from_bytes(bytes).map_err(|e| format!("not a serialized FMU state of this FMU ({e})"))?;
        if !rest.is_empty() {
            return Err(format!("{} bytes follow the serialized FMU state", rest.len()));
        }
        if wrapped.format != SERIALIZATION_FORMAT
            || wrapped.model_identifier != M::INFO.model_identifier
            || wrapped.guid != self.guid.as_str()
        {
            return Err(format!(
                "the serialized FMU state is of {} {} (format {}), not of this FMU",
                wrapped.model_identifier, wrapped.guid, wrapped.format
            ));
        }
        let snapshot = wrapped.snapshot;
        // Only the states an instance of this framework and interface can be
        // in: it never returns fmi2Pending or fmi2Fatal, so no step is ever in
        // progress or canceled, and nothing is fatal.
        let reachable = match snapshot.state {
            State::Instantiated | State::InitializationMode | State::Terminated | State::Error => true,
            State::StepComplete | State::StepFailed => self.interface == Interface::CoSimulation,
            State::EventMode | State::ContinuousTimeMode => self.interface == Interface::ModelExchange,
            State::StepInProgress | State::StepCanceled | State::Fatal => false,
        };
        if !reachable {
            return Err(format!(
                "the serialized FMU state is in state {:?}, which a {} instance cannot be in",
                snapshot.state,
                self.interface.name()
            ));
        }
        if !snapshot.start_time.is_finite() || snapshot.stop_time.is_some_and(|s| !s.is_finite()) {
            return Err("the serialized FMU state has a non-finite start or stop time".into());
        }
        // The parameters and inputs first, then the model's own consistency:
        // only a state that passes both may evaluate its outputs (a model
        // may rely on valid parameters to compute them).
        let table = M::variables();
        for var in table
            .iter()
            .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        {
            let value = var.value(&snapshot.model);
            if var.validity.check(value).is_err() {
                return Err(format!("the serialized FMU state has {} = {value}", var.name));
            }
        }
        snapshot.model.check_restored()?;
        // Every other Real at once (a model's batch getter shares its work;
        // one row at a time, BallScrewEHSA evaluated its outputs 41 times).
        let computed: Vec<u32> = (0..table.len() as u32)
            .filter(|&i| {
                let v = &table[i as usize];
                v.ty() == Type::Real && !matches!(v.causality, Causality::Parameter | Causality::Input)
            })
            .collect();
        let mut values = vec![0.0; computed.len()];
        snapshot.model.get_reals(&computed, &mut values);
        if let Some((&vr, value)) = computed.iter().zip(&values).find(|(_, x)| !x.is_finite()) {
            return Err(format!(
                "the serialized FMU state has {} = {value}",
                table[vr as usize].name
            ));
        }
        Ok(snapshot)
    }

    /// `fmi2GetDirectionalDerivative`: unknowns are outputs (and state
    /// derivatives in Model Exchange, calculated parameters in
    /// Initialization Mode), knowns are inputs (and continuous states in
    /// Model Exchange, parameters in Initialization Mode).
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), Failure> {
        let Some(derivative) = M::DIRECTIONAL_DERIVATIVE else {
            return Err("this FMU provides no directional derivatives (providesDirectionalDerivative = false)".into());
        };
        let initializing = self.state == State::InitializationMode;
        let exchange = self.interface == Interface::ModelExchange;
        for &vr in unknowns {
            let var = Self::typed(vr, Type::Real)?;
            let ok = var.causality == Causality::Output
                || exchange && var.derivative_of.is_some()
                || initializing && var.causality == Causality::CalculatedParameter;
            if !ok {
                return Err(format!(
                    "{} (value reference {vr}) is {}, not an unknown here",
                    var.name,
                    article(var.causality.as_str())
                ));
            }
        }
        for (&vr, &s) in knowns.iter().zip(seed) {
            let var = Self::typed(vr, Type::Real)?;
            let ok = var.causality == Causality::Input
                || exchange && var.state.is_some()
                || initializing && var.causality == Causality::Parameter;
            if !ok {
                return Err(format!(
                    "{} (value reference {vr}) is {}, not a known here",
                    var.name,
                    article(var.causality.as_str())
                ));
            }
            if !s.is_finite() {
                return Err(format!("seed {s} for {} is not finite", var.name));
            }
        }
        if let Some(why) = self.model.directional_derivatives_refused() {
            return Err(why.into());
        }
        derivative(&mut self.model, unknowns, knowns, seed, out);
        match unknowns.iter().zip(out.iter()).find(|(_, x)| !x.is_finite()) {
            Some((&vr, &x)) => Err(not_finite(&format!("d {}", M::variables()[vr as usize].name), x)),
            None => Ok(()),
        }
    }

    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<(), Failure> {
        let Some(derivatives) = M::INPUT_DERIVATIVES else {
            return Err("this FMU does not interpolate inputs (canInterpolateInputs = false)".into());
        };
        let max = derivatives.max_order;
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let var = Self::typed(vr, Type::Real)?;
            if var.causality != Causality::Input {
                return Err(format!("{} (value reference {vr}) is not an input", var.name));
            }
            if order < 1 || order as usize > max {
                return Err(format!("order {order} for {} is not in 1..={max}", var.name));
            }
            if !value.is_finite() {
                return Err(format!("derivative {value} of {} is not finite", var.name));
            }
            (derivatives.check)(&self.model, var, order as usize, value)?;
        }
        // Every value checked before any is applied.
        let table = M::variables();
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            (derivatives.set)(&mut self.model, &table[vr as usize], order as usize, value);
        }
        Ok(())
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Result<(), Failure> {
        let Some(derivatives) = M::OUTPUT_DERIVATIVES else {
            return Err("this FMU provides no output derivatives (maxOutputDerivativeOrder = 0)".into());
        };
        let max = derivatives.max_order;
        if let Some(why) = self.model.derivatives_refused() {
            return Err(why.into());
        }
        for ((&vr, &order), value) in vrs.iter().zip(orders).zip(values.iter_mut()) {
            let var = Self::typed(vr, Type::Real)?;
            if var.causality != Causality::Output {
                return Err(format!("{} (value reference {vr}) is not an output", var.name));
            }
            if order < 1 || order as usize > max {
                return Err(format!("order {order} for {} is not in 1..={max}", var.name));
            }
            *value = (derivatives.get)(&mut self.model, var, order as usize);
            if !value.is_finite() {
                return Err(not_finite(&format!("d {}/dt", var.name), *value));
            }
        }
        Ok(())
    }

    /// fmi2OK, fmi2Warning (logged) or fmi2Discard (logged; the instance is
    /// then in StepFailed, at the last time it reached). Inlined into its one
    /// caller, `fmi2DoStep` (out of line it cost 80 instructions a step).
    #[inline(always)]
    pub fn do_step(&mut self, current_point: f64, step: f64) -> Result<Status, Failure> {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!("communicationStepSize = {step} must be finite and > 0"));
        }
        let time = self.model.time();
        if !current_point.is_finite() || !same_time(current_point, time) {
            return Err(format!(
                "currentCommunicationPoint = {current_point} is not the FMU's time {time}"
            ));
        }
        let end = current_point + step;
        if !end.is_finite() {
            return Err(format!(
                "the step from {current_point} by {step} ends at {end}, not a finite time"
            ));
        }
        if let Some(stop) = self.stop_time
            && end > stop
            && !same_time(end, stop)
        {
            return Err(format!(
                "the step to {end} passes the stopTime {stop} given to fmi2SetupExperiment"
            ));
        }
        let outcome = self.model.do_step(current_point, step);
        // Parameters or inputs beyond the model's numerical range can make a
        // step overflow: an error, never an fmi2OK with inf or NaN in the
        // state. Checking the state only keeps the step cheap; an output that
        // overflows from a finite state is refused when it is read.
        self.model
            .check_state()
            .map_err(|why| format!("the step to t = {end} failed: {why}"))?;
        match outcome {
            Step::Ok => Ok(Status::Ok),
            Step::Warning(why) => {
                self.warn(&format!("fmi2DoStep: {why}"));
                Ok(Status::Warning)
            }
            Step::Discard(why) => {
                let reached = self.model.time();
                let message = format!("fmi2DoStep: step to t = {end} discarded at t = {reached}: {why}");
                self.log(Status::Discard, CATEGORY_WARNING, &message);
                // FMI 3.0 stays in Step Mode, at lastSuccessfulTime.
                if self.fmi3.is_none() {
                    self.state = State::StepFailed;
                }
                Ok(Status::Discard)
            }
            Step::Error(why) => Err(why),
        }
    }

    fn model_exchange(&self) -> Result<super::ModelExchange<M>, Failure> {
        M::MODEL_EXCHANGE.ok_or_else(|| "this FMU does not provide Model Exchange".into())
    }

    /// An array the standard sizes by the number of states (`what`: its name).
    fn check_states_length(&self, what: &str, n: usize) -> Result<(), Failure> {
        let states = self.states.len();
        if n != states {
            return Err(format!("{what} = {n}, but this FMU has {states} continuous states"));
        }
        Ok(())
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, time: f64) -> Result<(), Failure> {
        let me = self.model_exchange()?;
        if !time.is_finite() {
            return Err(format!("time = {time} is not finite"));
        }
        if time < self.start_time && !same_time(time, self.start_time) {
            return Err(format!("time = {time} is before the start time {}", self.start_time));
        }
        (me.set_time)(&mut self.model, time);
        Ok(())
    }

    /// `fmi2SetContinuousStates`: every value checked before any is applied.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), Failure> {
        self.check_states_length("nx", x.len())?;
        let table = M::variables();
        if let Some((&vr, &value)) = self.states.iter().zip(x).find(|(_, v)| !v.is_finite()) {
            return Err(format!(
                "state {} = {value} is not finite; no state was changed",
                table[vr as usize].name
            ));
        }
        for (&vr, &value) in self.states.iter().zip(x) {
            if let Some(state) = table[vr as usize].state {
                (state.set)(&mut self.model, value);
            }
        }
        Ok(())
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), Failure> {
        self.check_states_length("nx", x.len())?;
        // Together: a model's batch getter shares its work between them.
        self.model.get_reals(&self.states, x);
        Ok(())
    }

    /// `fmi2GetDerivatives`: the derivative rows, read together.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), Failure> {
        self.check_states_length("nx", dx.len())?;
        self.model.get_reals(&self.derivatives, dx);
        match self.derivatives.iter().zip(dx.iter()).find(|(_, x)| !x.is_finite()) {
            Some((&vr, &x)) => Err(not_finite(M::variables()[vr as usize].name, x)),
            None => Ok(()),
        }
    }

    pub fn get_nominals(&mut self, x: &mut [f64]) -> Result<(), Failure> {
        self.check_states_length("nx", x.len())?;
        let table = M::variables();
        for (&vr, value) in self.states.iter().zip(x.iter_mut()) {
            *value = table[vr as usize].state.map_or(1.0, |s| s.nominal);
        }
        Ok(())
    }

    /// `fmi2GetEventIndicators`: the indicator rows, read together.
    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<(), Failure> {
        let n = self.indicators.len();
        if z.len() != n {
            return Err(format!(
                "ni = {}, but this FMU has {n} event indicators (numberOfEventIndicators = {n})",
                z.len()
            ));
        }
        self.model.get_reals(&self.indicators, z);
        match self.indicators.iter().zip(z.iter()).find(|(_, x)| !x.is_finite()) {
            Some((&vr, &x)) => Err(not_finite(M::variables()[vr as usize].name, x)),
            None => Ok(()),
        }
    }

    pub fn number_of_event_indicators(&self) -> usize {
        self.indicators.len()
    }

    pub fn enter_event_mode(&mut self) -> Result<(), Failure> {
        self.state = State::EventMode;
        Ok(())
    }

    /// `fmi2NewDiscreteStates`: the model's discrete state follows its
    /// continuous one (which may jump, e.g. a velocity to 0 where a rod
    /// sticks); the answer says so and gives the next time event.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Failure> {
        let me = self.model_exchange()?;
        let changed = (me.update_discrete_states)(&mut self.model);
        let next = (me.next_time_event)(&self.model);
        if let Some(t) = next
            && !(t.is_finite() && t > self.model.time())
        {
            return Err(format!(
                "the model's next time event {t} is not a finite time after {}",
                self.model.time()
            ));
        }
        Ok(EventInfo {
            new_discrete_states_needed: false,
            terminate_simulation: false,
            nominals_of_continuous_states_changed: false,
            values_of_continuous_states_changed: changed,
            next_event_time: next,
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<(), Failure> {
        self.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// `fmi2CompletedIntegratorStep`: (enterEventMode, terminateSimulation).
    /// No step events: the state is only checked.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Failure> {
        self.model
            .check_state()
            .map_err(|why| format!("the integrator's step left an invalid state: {why}"))?;
        Ok((false, false))
    }

    pub fn number_of_states(&self) -> usize {
        self.states.len()
    }

    /// `fmi3GetFloat64`: the Reals of the table and, at `time_vr`, the
    /// independent variable.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64], time_vr: u32) -> Result<(), Failure> {
        if !vrs.contains(&time_vr) {
            return self.get_real(vrs, out);
        }
        for (vr, value) in vrs.iter().zip(out.iter_mut()) {
            if *vr == time_vr {
                *value = self.model.time();
            } else {
                self.get_real(std::slice::from_ref(vr), std::slice::from_mut(value))?;
            }
        }
        Ok(())
    }

    /// `fmi3EnterEventMode`: from Continuous-Time Mode, or from Step Mode
    /// if the Co-Simulation importer said it uses Event Mode.
    pub fn enter_event_mode_fmi3(&mut self) -> Result<(), Failure> {
        if self.interface == Interface::CoSimulation && !self.fmi3.is_some_and(|f| f.event_mode_used) {
            return Err("eventModeUsed was false at fmi3InstantiateCoSimulation: no Event Mode".into());
        }
        self.enter_event_mode()
    }

    /// `fmi3EnterStepMode`: Event Mode to Step Mode (Co-Simulation).
    pub fn enter_step_mode(&mut self) -> Result<(), Failure> {
        self.state = State::StepComplete;
        Ok(())
    }

    /// `fmi3UpdateDiscreteStates` (and a Co-Simulation model's events, if it
    /// has no Model Exchange to ask for time events).
    pub fn discrete_update(&mut self) -> Result<EventInfo, Failure> {
        if M::MODEL_EXCHANGE.is_some() {
            return self.new_discrete_states();
        }
        Ok(EventInfo {
            new_discrete_states_needed: false,
            terminate_simulation: false,
            nominals_of_continuous_states_changed: false,
            values_of_continuous_states_changed: false,
            next_event_time: None,
        })
    }

    pub fn status(&self, kind: StatusKind) -> Result<Status, Failure> {
        match kind {
            StatusKind::DoStepStatus => Ok(Status::Ok),
            other => Err(format!("{other:?} is not a status of type fmi2Status")),
        }
    }

    pub fn real_status(&self, kind: StatusKind) -> Result<f64, Failure> {
        match kind {
            StatusKind::LastSuccessfulTime => Ok(self.model.time()),
            other => Err(format!("{other:?} is not a status of type fmi2Real")),
        }
    }

    pub fn boolean_status(&self, kind: StatusKind) -> Result<bool, Failure> {
        match kind {
            StatusKind::Terminated => Ok(false),
            other => Err(format!("{other:?} is not a status of type fmi2Boolean")),
        }
    }

    pub fn string_status(&self, kind: StatusKind) -> Result<&'static str, Failure> {
        match kind {
            StatusKind::PendingStatus => {
                Err("no asynchronous step is pending (fmi2DoStep never returns fmi2Pending)".into())
            }
            other => Err(format!("{other:?} is not a status of type fmi2String")),
        }
    }
}

/// The message for a value the model cannot represent.
fn not_finite(name: &str, x: f64) -> Failure {
    format!(
        "{name} = {x} is not finite: parameters or inputs beyond the model's numerical range \
         (each accepted on its own, together they overflow); fmi2Reset or fmi2SetFMUstate recover"
    )
}

/// "a Real", "an Integer".
fn article(type_name: &str) -> String {
    let vowel = type_name.starts_with(['A', 'E', 'I', 'O', 'U', 'a', 'e', 'i', 'o', 'u']);
    format!("{} {type_name}", if vowel { "an" } else { "a" })
}

/// `scheme:` followed by anything, per RFC 3986's scheme syntax.
fn is_uri(s: &str) -> bool {
    match s.split_once(':') {
        Some((scheme, _)) => {
            let mut chars = scheme.chars();
            chars.next().is_some_and(|c| c.is_ascii_alphabetic())
                && chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c))
        }
        None => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uri_check() {
        assert!(is_uri("file:///tmp/x/resources"));
        assert!(is_uri("file:/C:/x"));
        assert!(!is_uri("/tmp/x"));
        assert!(!is_uri("C"));
        assert!(!is_uri(":x"));
    }

    #[test]
    fn communication_point_tolerance() {
        assert!(same_time(20.0, 19.999_999_999_999_996));
        assert!(!same_time(20.0, 20.000_001));
        assert!(same_time(0.0, 1e-14));
        assert!(!same_time(0.0, 1e-9));
    }
}
