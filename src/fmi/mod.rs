//! A small FMI 2.0 Co-Simulation framework. A model implements [`Model`]
//! (its variable table and its equations, in safe Rust); the framework
//! provides the state machine and argument checks ([`instance`]), the
//! modelDescription.xml ([`xml`]) and the C API ([`ffi`], the only place with
//! `unsafe` and C types).

pub mod docs;
pub mod ffi;
pub mod instance;
pub mod variables;
pub mod xml;

pub use instance::{Instance, Snapshot, State, Status};
pub use variables::{Causality, Type, Validity, Variability, Variable};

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

/// What the modelDescription says about a model besides its variables.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub default_experiment: DefaultExperiment,
    /// Highest order `fmi2GetRealOutputDerivatives` answers.
    pub max_output_derivative_order: usize,
    /// Highest order `fmi2SetRealInputDerivatives` accepts.
    pub max_input_derivative_order: usize,
}

/// A model the framework can export. The framework checks value references,
/// types, causalities, the FMI state and every value against the table's
/// [`Validity`] before it calls these methods.
pub trait Model: Clone + Serialize + DeserializeOwned + 'static {
    /// Where a variable lives: a model-defined tag, one per table row.
    type Slot: Copy + PartialEq + Debug + 'static;

    const INFO: ModelInfo;

    /// The GUID of the model description, [`xml::guid`], computed once.
    fn guid() -> &'static str;

    /// The variable table; a variable's value reference is its index.
    fn variables() -> &'static [Variable<Self::Slot>];

    /// A model with every variable at its start value.
    fn new() -> Self;

    fn get_real(&self, slot: Self::Slot) -> f64;

    /// Several values at once (a model may share work between them).
    fn get_reals(&self, slots: &mut dyn Iterator<Item = Self::Slot>, out: &mut [f64]) {
        for (slot, value) in slots.zip(out) {
            *value = self.get_real(slot);
        }
    }

    /// Stores a parameter or input that passed the table's checks.
    fn set_real(&mut self, slot: Self::Slot, value: f64);

    /// For models with Integer variables.
    fn get_integer(&self, _slot: Self::Slot) -> i32 {
        0
    }

    /// Stores an Integer parameter or input that passed the table's checks.
    fn set_integer(&mut self, _slot: Self::Slot, _value: i32) {}

    /// Cross-variable checks and set-up at `fmi2ExitInitializationMode`.
    fn exit_initialization(&mut self) -> Result<(), String>;

    /// (Re)starts the run at `start_time` (`fmi2EnterInitializationMode`).
    fn start(&mut self, start_time: f64);

    /// The model's current time.
    fn time(&self) -> f64;

    /// Advances from `time` (the importer's communication point, already
    /// checked to be the model's time) by `step > 0`.
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), String>;

    /// Sets the `order`-th time derivative of an input (1 <= order <= max).
    fn set_input_derivative(&mut self, slot: Self::Slot, order: usize, value: f64) -> Result<(), String>;

    /// The `order`-th time derivative of an output (1 <= order <= max).
    fn output_derivative(&self, slot: Self::Slot, order: usize) -> f64;

    /// `sum_j d unknown_i / d known_j * seed_j` for each unknown.
    fn directional_derivative(&self, unknowns: &[Self::Slot], knowns: &[Self::Slot], seed: &[f64], out: &mut [f64]);

    /// Internal consistency of a deserialized state, beyond the table checks.
    fn check_state(&self) -> Result<(), String>;
}
