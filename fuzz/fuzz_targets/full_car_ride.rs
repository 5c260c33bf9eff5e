//! The fuzz target of `full_car_ride`: fmu_conformance::fuzz's deserialize_state,
//! call_sequence or fmi3_call_sequence, picked by the first byte.
#![no_main]

fmu_conformance::fuzz_target!(full_car_ride);
