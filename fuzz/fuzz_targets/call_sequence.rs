//! Random call sequences with random arguments through the C API (see
//! ../harness.rs).
#![no_main]

include!("../harness.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| call_sequence(data));
