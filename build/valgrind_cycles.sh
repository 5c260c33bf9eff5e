#!/usr/bin/env bash
# Load/unload leak cycles of every packaged FMU (target/fmu/*.fmu and the FMI 3.0 ones in target/fmu/fmi3/, written by
# `cargo fmu`; or the .fmu files given as arguments), with
# conformance/src/bin/dlopen_cycles.rs:
#
#   (a) LEAK_CYCLES (1000) dlopen/instantiate/step/free/dlclose cycles per FMU without
#       valgrind: glibc's heap bytes in use (mallinfo2) must not grow beyond
#       the loader's one-off bookkeeping, VmRSS must stay flat;
#   (b) VALGRIND_CYCLES cycles per FMU under valgrind's memcheck: no byte
#       definitely or indirectly lost, no memory error.
#
# One summary line per phase; the full output (under target/valgrind_cycles/)
# only on failure. Without valgrind ($VALGRIND, default valgrind) it fails,
# unless VALGRIND_OPTIONAL=1.
#
# How many cycles under valgrind: memcheck reports every block still lost at
# exit, so a leak of any single cycle shows after that cycle; more cycles only
# repeat the same path (the first load, then the loads after an unload). The
# default of 5 runs that repeated path 4 times per FMU; the growth over many
# cycles is phase (a)'s job (1000 cycles, exact heap counts).
#
# Timing (2 cores, shared): under valgrind a cycle costs 0.4-0.65 s per FMU,
# as the code is translated again after each unload: the 12 FMUs of the
# workspace (6 FMI 2.0, 6 FMI 3.0) x 20 cycles took 104 s, x 5 about 30 s. Phase (a)
# takes a few seconds.
#
# The full run under valgrind, 1000 cycles per FMU: measured 1415 s (23.6 min)
# for the three FMUs of then, 0 bytes lost, 0 errors. valgrind keeps
# translations of the unloaded code, so its RSS reached 2.0 GB.
#
#   VALGRIND_CYCLES=1000 build/valgrind_cycles.sh
set -euo pipefail
cd "$(dirname "$0")/.."

CYCLES=${LEAK_CYCLES:-1000}
VALGRIND_CYCLES=${VALGRIND_CYCLES:-5}
VALGRIND=${VALGRIND:-valgrind}
LOGS=target/valgrind_cycles
# The loader in release: unoptimised, it made the valgrind phase take 138 s
# instead of about 35 s, more than its build's half minute of fat LTO.
BIN=target/release/dlopen_cycles
mkdir -p "$LOGS"

fail() { # message, log file
    echo "$1" >&2
    [ -n "${2:-}" ] && cat "$2" >&2
    echo "(log: $2)" >&2
    exit 1
}

seconds() { # since start (date +%s%N), decimals
    awk -v ns="$(($(date +%s%N) - $1))" -v d="$2" 'BEGIN { printf "%.*f", d, ns / 1e9 }'
}

shopt -s nullglob
if [ $# -gt 0 ]; then FMUS=("$@"); else FMUS=(target/fmu/*.fmu target/fmu/fmi3/*.fmu); fi
[ ${#FMUS[@]} -gt 0 ] || { echo "no target/fmu/*.fmu: run \`cargo fmu\` first" >&2; exit 1; }

cargo build --release --quiet -p fmu_conformance --bin dlopen_cycles >"$LOGS/build.log" 2>&1 ||
    fail "leak cycles: building dlopen_cycles failed" "$LOGS/build.log"

# (a) The exact heap and RSS checks, without valgrind.
start=$(date +%s%N)
"$BIN" --cycles "$CYCLES" "${FMUS[@]}" >"$LOGS/native.log" 2>&1 ||
    fail "leak cycles: ${#FMUS[@]} FMUs x $CYCLES load/unload cycles: FAILED" "$LOGS/native.log"
took=$(seconds "$start" 1)
# "... heap in use +0 B from 10% to the end, +2320 B from cycle 1 (allowed 4096 B), VmRSS +0 kB ..."
line=$(tail -n 1 "$LOGS/native.log")
heap_tenth=$(sed -E 's/.*heap in use ([+-][0-9]+) B from 10%.*/\1/' <<<"$line")
heap_first=$(sed -E 's/.*, ([+-][0-9]+) B from cycle 1.*/\1/' <<<"$line")
rss=$(sed -E 's/.*VmRSS ([+-][0-9]+) kB.*/\1/' <<<"$line")
unmapped=$(grep -c "unmapped after every dlclose" "$LOGS/native.log" || true)
if [ "$heap_tenth" = "+0" ]; then heap="heap in use unchanged from cycle $(((CYCLES + 9) / 10)) on (0 B)"; else heap="heap in use $heap_tenth B from cycle $(((CYCLES + 9) / 10)) on"; fi
echo "leak cycles: ${#FMUS[@]} FMUs x $CYCLES load/unload cycles: $heap, $heap_first B from cycle 1" \
    "(glibc's dlopen tables), RSS ${rss} kB, $unmapped of ${#FMUS[@]} binaries unmapped at every dlclose (${took} s)"

# (b) Under valgrind.
if ! command -v "$VALGRIND" >/dev/null; then
    if [ "${VALGRIND_OPTIONAL:-0}" = 1 ]; then
        echo "valgrind: $VALGRIND not found, skipped (VALGRIND_OPTIONAL=1)"
        exit 0
    fi
    echo "valgrind: $VALGRIND not found: install valgrind, or set VALGRIND_OPTIONAL=1 to skip this phase" >&2
    exit 1
fi
start=$(date +%s%N)
status=0
"$VALGRIND" --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect \
    "$BIN" --report-only --cycles "$VALGRIND_CYCLES" "${FMUS[@]}" >"$LOGS/valgrind.log" 2>&1 || status=$?
took=$(seconds "$start" 0)
lost() { # kind: bytes, 0 if valgrind printed no leak summary (all freed)
    grep -oE "$1 lost: [0-9,]+ bytes" "$LOGS/valgrind.log" | tail -n 1 | grep -oE "[0-9,]+" | tr -d , || echo 0
}
definite=$(lost definitely)
indirect=$(lost indirectly)
errors=$(grep -oE "ERROR SUMMARY: [0-9,]+ errors" "$LOGS/valgrind.log" | grep -oE "[0-9,]+" | tr -d , || echo "?")
summary="valgrind: ${#FMUS[@]} FMUs x $VALGRIND_CYCLES cycles: $((definite + indirect)) bytes lost, $errors errors (${took} s)"
[ "$status" = 0 ] || fail "$summary: FAILED (exit $status)" "$LOGS/valgrind.log"
echo "$summary"
