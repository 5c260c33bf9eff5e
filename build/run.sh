#!/usr/bin/env bash
# The main job: builds the FMU and simulates the paper's headline cases through
# fmpy, printing the result. `build/run.sh --paper [options]` regenerates the
# paper's whole parametric study instead (target/paper/).
set -euo pipefail
cd "$(dirname "$0")/.."
source build/venv.sh
cargo fmu
if [ "${1:-}" = "--paper" ]; then
    shift
    python examples/paper_study.py "$@"
else
    python examples/headline.py "$@"
fi
