//! An FMI 2.0 Co-Simulation and Model Exchange framework. A model implements [`Model`] (its
//! variable table and its equations, in safe Rust) and exports itself with
//! one line, [`export_fmi2!`]. The framework provides the state machine and
//! argument checks ([`instance`]), the modelDescription.xml ([`xml`]), the
//! documentation ([`docs`]), the units ([`units`]) and the C API ([`ffi`],
//! the only place with `unsafe` and C types).

#![deny(unsafe_code)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod docs;
#[allow(unsafe_code)]
pub mod ffi;
pub mod fmi3;
pub mod instance;
pub mod units;
pub mod variables;
pub mod xml;
pub mod xml3;

pub use instance::{Instance, Snapshot, State, Status};
pub use variables::{Access, Causality, Field, IntegerField, StateAccess, Type, Validity, Variability, Variable};

use serde::{Serialize, de::DeserializeOwned};
use std::fmt::Debug;

/// The experiment a model suggests (`DefaultExperiment`).
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// What the modelDescription says about a model besides its variables and
/// what the model's implementation of [`Model`] declares.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub default_experiment: DefaultExperiment,
    /// The model's part of documentation/index.html (HTML).
    pub documentation: &'static str,
    /// Whether `fmi2DoStep` takes any step size (`canHandleVariableCommunicationStepSize`).
    pub variable_step_size: bool,
}

/// A row of `M`'s variable table.
pub type Row<M> = Variable<M, <M as Model>::Tag>;

/// How a step ended. Warning and Discard carry the message for the log.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    Ok,
    /// Completed, with something the user should know.
    Warning(String),
    /// Not completed: the model stays at the last time it reached
    /// (`fmi2LastSuccessfulTime`), and the importer may retry from a saved
    /// FMU state or with a smaller step.
    Discard(String),
    Error(String),
}

/// Accepting `fmi2SetRealInputDerivatives`: inputs as polynomials over the
/// next step (`canInterpolateInputs`).
pub struct InputDerivatives<M: Model> {
    /// Highest order accepted (FMI 2.0 CS states only `canInterpolateInputs`;
    /// orders above this are refused with a message).
    pub max_order: usize,
    /// Why a value is refused, if it is; checked for the whole call before
    /// any value is applied.
    pub check: fn(&M, &Row<M>, usize, f64) -> Result<(), String>,
    pub set: fn(&mut M, &Row<M>, usize, f64),
}

/// Answering `fmi2GetRealOutputDerivatives` (`maxOutputDerivativeOrder`).
pub struct OutputDerivatives<M: Model> {
    pub max_order: usize,
    /// The model is lent mutably so that it may evaluate itself along its
    /// motion, in place; it must leave itself as it was, bit for bit.
    pub get: fn(&mut M, &Row<M>, usize) -> f64,
}

/// `fmi2GetDirectionalDerivative` (`providesDirectionalDerivative`):
/// `out_i = sum_j d unknown_i / d known_j * seed_j`, for value references the
/// framework has checked (unknowns: outputs, and calculated parameters in
/// Initialization Mode; knowns: inputs, and parameters in Initialization
/// Mode). Must not allocate. The model is lent mutably so that it may
/// evaluate itself at moved knowns, in place; it must leave itself as it
/// was, bit for bit.
pub type DirectionalDerivative<M> = fn(&mut M, &[u32], &[u32], &[f64], &mut [f64]);

/// Model Exchange (`<ModelExchange>`). The continuous states and their
/// derivatives are rows of the variable table ([`Variable::state`],
/// [`Variable::derivative_of`]), read and written through the rows'
/// accessors; the model adds how the time reaches it, its time events and
/// its state events: event indicators that are rows of the table too, and
/// what changes at an event.
pub struct ModelExchange<M: Model> {
    /// `fmi2SetTime`, with a time checked finite and not before the start:
    /// the time the continuous-time equations are evaluated at.
    pub set_time: fn(&mut M, f64),
    /// The first time event strictly after the model's time, if any: asked
    /// when initialization ends and at every event (`nextEventTime`).
    pub next_time_event: fn(&M) -> Option<f64>,
    /// The names of the table's rows (continuous Reals) that are the event
    /// indicators, in their order (`numberOfEventIndicators`, FMI 3.0's
    /// `ModelStructure/EventIndicator`): a state event is where one changes
    /// sign.
    pub event_indicators: &'static [&'static str],
    /// At every event (`fmi2NewDiscreteStates`, `fmi3UpdateDiscreteStates`):
    /// the model's discrete state follows its continuous state and inputs;
    /// returns whether a continuous state was changed
    /// (`valuesOfContinuousStatesChanged`). Must not allocate.
    pub update_discrete_states: fn(&mut M) -> bool,
}

impl<M: Model> ModelExchange<M> {
    /// Model Exchange without state events: the time and its time events.
    pub const fn new(set_time: fn(&mut M, f64), next_time_event: fn(&M) -> Option<f64>) -> Self {
        Self {
            set_time,
            next_time_event,
            event_indicators: &[],
            update_discrete_states: |_| false,
        }
    }
}

/// A named set of parameter values, set before initialization, that a model
/// declares beside its defaults ([`Model::CONFIGURATIONS`]): the
/// conformance suite runs its allocation, thread and FMU-state checks in
/// each, and the fuzz targets instantiate in each.
#[derive(Clone, Copy, Debug)]
pub struct Configuration {
    pub name: &'static str,
    /// `(variable name, value)`; an Integer variable's value as an integral `f64`.
    pub values: &'static [(&'static str, f64)],
}

/// A model the framework can export. The framework checks value references,
/// types, causalities, the FMI state and every value against the table's
/// [`Validity`] before it calls into the model. The capabilities written to
/// modelDescription.xml follow from what the model provides here.
pub trait Model: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// The model's own label of a variable, for its batch getter and its
    /// derivatives (`()` where the accessors suffice).
    type Tag: Copy + PartialEq + Debug + Send + Sync + 'static;

    const INFO: ModelInfo;

    /// The variable table; a variable's value reference is its index.
    fn variables() -> &'static [Row<Self>];

    /// A model with every variable at its start value.
    fn new() -> Self;

    /// Several Real values at once (`vrs` checked to be Reals); a model may
    /// override this to share work between them. Must not allocate.
    fn get_reals(&self, vrs: &[u32], out: &mut [f64]) {
        let table = Self::variables();
        for (&vr, value) in vrs.iter().zip(out) {
            *value = table[vr as usize].value(self);
        }
    }

    /// Cross-variable checks and set-up at `fmi2ExitInitializationMode`.
    fn exit_initialization(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// For Model Exchange instances only, at `fmi2ExitInitializationMode`
    /// after [`Model::exit_initialization`]: the set-up the importer's
    /// integration needs, or why this instance, as its parameters stand,
    /// cannot run as Model Exchange (then the model is restored as it was).
    fn enter_model_exchange(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// Why output and directional derivatives cannot be given as the model
    /// stands, if so: the calls are refused with this message rather than
    /// answered wrongly.
    fn derivatives_refused(&self) -> Option<&'static str> {
        None
    }

    /// Why directional derivatives cannot be given, if so (by default, as
    /// for [`Model::derivatives_refused`]).
    fn directional_derivatives_refused(&self) -> Option<&'static str> {
        self.derivatives_refused()
    }

    /// (Re)starts the run at `start_time` (`fmi2EnterInitializationMode`).
    fn start(&mut self, start_time: f64);

    /// The model's current time.
    fn time(&self) -> f64;

    /// Advances from `time` (the importer's communication point, already
    /// checked to be the model's time) by `step > 0`. Must not allocate on
    /// success.
    fn do_step(&mut self, time: f64, step: f64) -> Step;

    /// Whether a step left the state finite and consistent (after every
    /// step: keep it cheap).
    fn check_state(&self) -> Result<(), String>;

    /// Internal consistency of a deserialized state beyond the table checks:
    /// everything a step could not have broken as well.
    fn check_restored(&self) -> Result<(), String> {
        self.check_state()
    }

    const INPUT_DERIVATIVES: Option<InputDerivatives<Self>> = None;
    const OUTPUT_DERIVATIVES: Option<OutputDerivatives<Self>> = None;
    const DIRECTIONAL_DERIVATIVE: Option<DirectionalDerivative<Self>> = None;
    /// Offered as Model Exchange too (same binary and modelIdentifier).
    const MODEL_EXCHANGE: Option<ModelExchange<Self>> = None;
    /// Configurations beside the defaults the conformance suite must run
    /// too (a guarantee not tested in every configuration is not one):
    /// e.g. a model's opt-in physics switched on.
    const CONFIGURATIONS: &'static [Configuration] = &[];
}

/// The continuous states of Model Exchange in their order (the order of the
/// derivative rows, as `ModelStructure/Derivatives` lists them): each state's
/// and its derivative's value reference.
pub fn continuous_states<M: Model>() -> Vec<(u32, u32)> {
    let table = M::variables();
    table
        .iter()
        .enumerate()
        .filter_map(|(i, v)| {
            let state = table.iter().position(|w| Some(w.name) == v.derivative_of)?;
            Some((state as u32, i as u32))
        })
        .collect()
}

/// The value references of the event indicators in their order (empty
/// without Model Exchange).
pub fn event_indicators<M: Model>() -> Vec<u32> {
    let table = M::variables();
    let names = M::MODEL_EXCHANGE.map_or(&[][..], |me| me.event_indicators);
    names
        .iter()
        .filter_map(|name| table.iter().position(|v| v.name == *name))
        .map(|i| i as u32)
        .collect()
}

/// Capabilities as the modelDescription states them, derived from the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    pub can_interpolate_inputs: bool,
    pub max_input_derivative_order: usize,
    pub max_output_derivative_order: usize,
    pub provides_directional_derivative: bool,
    pub variable_step_size: bool,
    pub model_exchange: bool,
}

pub fn capabilities<M: Model>() -> Capabilities {
    let input = M::INPUT_DERIVATIVES.map_or(0, |d| d.max_order);
    Capabilities {
        can_interpolate_inputs: input > 0,
        max_input_derivative_order: input,
        max_output_derivative_order: M::OUTPUT_DERIVATIVES.map_or(0, |d| d.max_order),
        provides_directional_derivative: M::DIRECTIONAL_DERIVATIVE.is_some(),
        variable_step_size: M::INFO.variable_step_size,
        model_exchange: M::MODEL_EXCHANGE.is_some(),
    }
}

/// Checks the table once: unique names, known units, dependencies that name
/// inputs or states, start values that pass their own checks, one Real
/// derivative per Real state, states only with Model Exchange. The XML generator and
/// the conformance suite call it; a model that fails it is not exported.
pub fn check_table<M: Model>() -> Result<(), String> {
    let table = M::variables();
    for (i, v) in table.iter().enumerate() {
        if table[..i].iter().any(|w| w.name == v.name) {
            return Err(format!("variable {} is declared twice", v.name));
        }
        v.unit()?;
        for dep in v.depends_on {
            match table.iter().find(|w| w.name == *dep) {
                Some(w) if w.causality == Causality::Input || w.state.is_some() => {}
                Some(_) => {
                    return Err(format!(
                        "{} depends on {dep}, which is neither an input nor a continuous state",
                        v.name
                    ));
                }
                None => return Err(format!("{} depends on {dep}, which is not a variable", v.name)),
            }
        }
        if let Some(start) = v.start
            && let Err(why) = v.validity.check(start)
        {
            return Err(format!("start value {start} of {}: {why}", v.name));
        }
        if !v.depends_on.is_empty() && v.causality != Causality::Output {
            return Err(format!("{} is not an output but lists dependencies", v.name));
        }
        if (v.state.is_some() || v.derivative_of.is_some()) && v.ty() != Type::Real {
            return Err(format!("{} is a state or a derivative but not a Real", v.name));
        }
        if v.state.is_some() {
            if M::MODEL_EXCHANGE.is_none() {
                return Err(format!(
                    "{} is a continuous state of a model without Model Exchange",
                    v.name
                ));
            }
            let derivatives = table.iter().filter(|w| w.derivative_of == Some(v.name)).count();
            if derivatives != 1 {
                return Err(format!("state {} has {derivatives} derivatives, not one", v.name));
            }
        }
        if let Some(state) = v.derivative_of
            && !table.iter().any(|w| w.name == state && w.state.is_some())
        {
            return Err(format!(
                "{} is the derivative of {state}, which is not a continuous state",
                v.name
            ));
        }
    }
    let indicators = M::MODEL_EXCHANGE.map_or(&[][..], |me| me.event_indicators);
    for (i, name) in indicators.iter().enumerate() {
        if indicators[..i].contains(name) {
            return Err(format!("event indicator {name} is listed twice"));
        }
        match table.iter().find(|v| v.name == *name) {
            None => return Err(format!("event indicator {name} is not a variable")),
            Some(v) if v.ty() != Type::Real || v.variability != Variability::Continuous => {
                return Err(format!("event indicator {name} is not a continuous Real"));
            }
            Some(_) => {}
        }
    }
    Ok(())
}
