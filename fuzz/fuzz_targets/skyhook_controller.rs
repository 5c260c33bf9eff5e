//! The fuzz target of `skyhook_controller`: fmu_conformance::fuzz's deserialize_state,
//! call_sequence or fmi3_call_sequence, picked by the first byte.
#![no_main]

fmu_conformance::fuzz_target!(skyhook_controller);
