//! The QuarterCarRoad FMU's binary: the framework's exports for
//! [`ballscrew_ehsa::quarter_car::QuarterCarRoad`]. Built by `cargo fmu`
//! (`cargo build --release --example quarter_car_road --no-default-features
//! --features quarter-car-fmu`).

#![allow(unsafe_code)]

#[allow(non_snake_case)]
mod exports {
    use ballscrew_ehsa::fmi::ffi::prelude::*;
    type M = ballscrew_ehsa::quarter_car::QuarterCarRoad;
    include!("../src/fmi/ffi/exports.rs");
}
