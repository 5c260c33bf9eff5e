#!/usr/bin/env bash
# The whole test suite: formatting, lints, docs, Rust tests, and the Python
# tests that load the packaged FMU through fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."
source build/venv.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
cargo clippy --example quarter_car_road --no-default-features --features quarter-car-fmu --quiet -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
cargo fmu
cargo test --workspace
FUZZ_SECONDS=15 bash fuzz/smoke.sh
python -m pytest tests/python
