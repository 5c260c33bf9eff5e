#!/usr/bin/env bash
# The whole test suite: formatting, lints, docs, the other platforms' binaries
# and their tests under wine and qemu-user (build/cross/test.sh), Rust tests
# (the conformance suite on every FMU), the load/unload leak cycles (and
# valgrind), a fuzz smoke run, and the Python tests that load the packaged
# FMUs (which then carry every platform's binary) through fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."
source build/venv.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
cargo fmu
# win64 and aarch64-linux, built and tested under wine and qemu-user; the
# darwin builds (checked as files only, never run here) would add about 5
# minutes: CROSS_PLATFORMS="win64 aarch64-linux darwin64 aarch64-darwin" adds them.
CROSS_PLATFORMS="${CROSS_PLATFORMS:-win64 aarch64-linux}" bash build/cross/test.sh
cargo test --workspace
bash build/valgrind_cycles.sh
FUZZ_SECONDS=15 bash fuzz/smoke.sh
python -m pytest tests/python
