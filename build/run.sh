#!/usr/bin/env bash
# The main job: builds the FMUs and simulates the paper's headline cases through
# fmpy, printing the result. See usage() for the other jobs.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
    cat <<'EOF'
usage: bash build/run.sh [--paper [OPTIONS] | --cosim [OPTIONS] | --vehicle [OPTIONS] | --help]

  (no argument)      build target/fmu/*.fmu and simulate the paper's three headline
                     cases through fmpy (prints a table)
  --paper [OPTIONS]  regenerate the paper's whole parametric study into target/paper/
                     (OPTIONS: see `bash build/run.sh --paper --help`, e.g. --workers N,
                     --scheduler ADDRESS)
  --cosim [OPTIONS]  the co-simulation report with a quarter car into target/cosim/
                     (OPTIONS: see `bash build/run.sh --cosim --help`)
  --vehicle [OPTIONS] the full car with four harvesters into target/vehicle/report.md:
                     ISO 8608 power per corner, a one-sided bump, comfort against harvest
                     for fixed loads and the skyhook (OPTIONS: see
                     `bash build/run.sh --vehicle --help`; ~7 min on 2 cores)
  --help, -h         this text

The first run sets up target/venv (~550 MB, a few minutes) and builds the FMUs in
release (several minutes on 2 cores); later runs take seconds. See README.md.
EOF
}

case "${1:-}" in
    "") job=headline ;;
    --paper | --cosim | --vehicle) job="${1#--}"; shift ;;
    -h | --help) usage; exit 0 ;;
    *)
        echo "build/run.sh: unknown argument '$1'" >&2
        usage >&2
        exit 2
        ;;
esac
if [ "$job" = headline ] && [ $# -gt 0 ]; then
    echo "build/run.sh: the headline job takes no arguments" >&2
    usage >&2
    exit 2
fi

stages=3
[ "$job" = vehicle ] && stages=4
stage() { echo "== run.sh [$1/$stages] $2" >&2; }

stage 1 "Python environment: target/venv (requirements/examples.txt)"
source build/venv.sh examples
stage 2 "cargo fmu: the release build of every FMU crate, packaged into target/fmu/ (first run: several minutes)"
cargo fmu
case "$job" in
    headline)
        stage 3 "the paper's headline cases through fmpy (examples/headline.py)"
        python examples/headline.py
        ;;
    paper)
        stage 3 "the paper's parametric study through fmpy (examples/paper_study.py)"
        python examples/paper_study.py "$@"
        ;;
    cosim)
        stage 3 "the co-simulation report (examples/cosim/report.py)"
        python examples/cosim/report.py "$@"
        ;;
    vehicle)
        stage 3 "the monolithic full car (cargo build --release --example full_car_reference)"
        cargo build --release --example full_car_reference
        stage 4 "the full-car report (python -m ehsa_fmu.vehicle_report)"
        python -m ehsa_fmu.vehicle_report "$@"
        ;;
esac
