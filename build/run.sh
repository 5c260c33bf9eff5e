#!/usr/bin/env bash
# The main job: builds the FMU and simulates the paper's headline cases through
# fmpy, printing the result. `build/run.sh --paper [options]` regenerates the
# paper's whole parametric study instead (target/paper/), `build/run.sh --cosim
# [options]` the co-simulation report with a quarter car (target/cosim/).
set -euo pipefail
cd "$(dirname "$0")/.."
source build/venv.sh
cargo fmu
if [ "${1:-}" = "--paper" ]; then
    shift
    python examples/paper_study.py "$@"
elif [ "${1:-}" = "--cosim" ]; then
    shift
    python examples/cosim/report.py "$@"
else
    python examples/headline.py "$@"
fi
