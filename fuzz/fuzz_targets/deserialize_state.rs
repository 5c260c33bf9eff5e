//! fmi2DeSerializeFMUstate on arbitrary bytes, then fmi2SetFMUstate of what
//! deserializes, a step and fmi2GetReal (see ../harness.rs).
#![no_main]

include!("../harness.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| deserialize_state(data));
