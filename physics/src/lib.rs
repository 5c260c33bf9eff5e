//! The physics of the ball-screw energy-harvesting shock absorber: pure Rust,
//! no FFI, no globals. Eq. numbers refer to the paper (see the README).
//!
//! The stroke `z = x - y` (body minus base) obeys Eq. 6 in its general form,
//! `m_eq z'' + c_eq z' + k z = -m y''`, where the base motion `y` is the
//! paper's internal sine `A sin(2 pi f t)` plus an external base motion.

#![forbid(unsafe_code)]

mod closed_form;
pub mod extended;
pub mod full_car;
pub mod harmonic;
pub mod multi_input;
mod outputs;
mod params;
pub mod quarter_car;
pub mod road;
mod scalar;
mod stepper;
pub mod strut;

pub use closed_form::{SineResponse, optimal_load};
pub use outputs::{Point, Quantity, evaluate, time_derivatives};
pub use params::{Input, Inputs, K_HARD, K_SOFT, Param, Params};
pub use scalar::{Dual, Scalar};
pub use stepper::{Harvester, InputRates, MAX_INPUT_DERIVATIVE_ORDER, augmented_matrix};
