//! Tests only: see tests/fmu_runner.rs.
