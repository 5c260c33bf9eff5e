//! Ball-screw energy-harvesting shock absorber (BS-EHSA) as an FMI 2.0
//! Co-Simulation FMU.
//!
//! - [`physics`]: the model of the paper, pure Rust, integrated exactly.
//! - [`fmi`]: a small FMI 2.0 Co-Simulation framework; its `ffi` module holds
//!   all `unsafe` code and C types.
//! - [`ehsa`]: the FMU's variable table and its glue to the physics.

#![deny(unsafe_code)]

pub mod ehsa;
#[allow(unsafe_code)]
pub mod fmi;
pub mod physics;
pub mod quarter_car;

/// The model this library's exported `fmi2*` symbols serve.
pub type ExportedModel = ehsa::BallScrewEhsa;
