#!/usr/bin/env bash
# The main job: builds the FMU and simulates the paper's headline case
# through fmpy, printing the result.
set -euo pipefail
cd "$(dirname "$0")/.."
source build/venv.sh
cargo fmu
python examples/headline.py "$@"
