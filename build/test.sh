#!/usr/bin/env bash
# The whole test suite, stage by stage: the Debian packages it needs; the
# Python environment and the cross toolchains (installed in the background);
# rustfmt, clippy, rustdoc, `cargo fmu`, ruff; the other platforms' binaries
# and their tests under wine and qemu-user (build/cross/test.sh); the Rust
# tests (the conformance suite on every FMU, its fuzz functions included:
# pseudo-random inputs, the regressions, sequences in every configuration);
# the load/unload leak cycles (and valgrind); the Python tests that load the
# packaged FMUs (which then carry every platform's binary) through fmpy.
# Every stage runs even after one fails; a summary of all of them comes last,
# and the exit status is non-zero if any failed. Each stage's output is also
# kept in target/test-logs/<stage>.log.
#
# FUZZ_SMOKE=1 adds the coverage-guided libFuzzer run of every FMU's target
# (fuzz/smoke.sh, beside pytest: 15 s each, with AddressSanitizer), which
# needs the nightly toolchain (skipped, and said so, without it) and installs
# cargo-fuzz into ~/.cargo/bin when it is missing. Its instrumented build
# takes 7.5 minutes on the 2-core machine, which CI's 45 minutes do not
# leave: CI runs the fuzz functions through cargo test, and fuzzing
# campaigns run fuzz/smoke.sh (README.md, Fuzzing).
set -uo pipefail
cd "$(dirname "$0")/.."
logs=target/test-logs
mkdir -p "$logs"
if [ $# -gt 0 ]; then
    echo "usage: bash build/test.sh   (no arguments: the whole suite; README.md, Development)" >&2
    exit 2
fi

# Line tables rather than full debug info in the dev and test builds (cargo
# test, the examples pytest runs): backtraces keep file and line, and linking
# the 43 test binaries takes less time.
export CARGO_PROFILE_DEV_DEBUG=line-tables-only
# No incremental caches: the suite builds each crate once per run, and they
# would take about 0.9 GB of target/debug (the disk of a CI machine has run
# out with them).
export CARGO_INCREMENTAL=0

# The disk: a fresh run fills about 6.6 GB of target/ as du counts it (the
# cross builds, the std's sysroot, 1.4 GB of hard links to rustup's files where
# they share a disk, wine's prefix, the Python environment, the test builds)
# and about 2 GB outside it (Debian's packages, cargo's registry). Said at the
# start and the end, so a run that fails with "No space left on device" shows
# what it had.
need_gb=9
free_gb() { df -Pk target | awk 'NR == 2 { printf "%.1f", $4 / 1048576 }'; }
echo "test.sh: $(free_gb) GB free on the disk of target/ (a fresh run needs about $need_gb GB)" >&2
if awk -v f="$(free_gb)" -v n="$need_gb" 'BEGIN { exit !(f < n) }'; then
    echo "test.sh: WARNING: less than $need_gb GB free; stages may fail with 'No space left on device'" >&2
fi

fuzz_smoke="${FUZZ_SMOKE:-0}"
names=() statuses=() details=() times=()
total=$((fuzz_smoke == 1 ? 14 : 12))
index=0
passed=0 failed=0

log_of() { echo "$logs/$(tr ' ' '_' <<<"$1" | tr -cd 'A-Za-z0-9_-').log"; }

# record NAME LOG STATUS SECONDS: a finished stage, for the summary.
record() {
    names+=("$1")
    times+=("$4 s")
    if [ "$3" = 0 ]; then statuses+=(ok); else statuses+=(FAILED); fi
    detail "$1" "$2" "$3"
    details+=("$DETAIL")
}

# stage NAME COMMAND...: runs COMMAND, its output shown and kept in the log.
stage() {
    local name="$1" log start status
    shift
    index=$((index + 1))
    log="$(log_of "$name")"
    echo "== test.sh [$index/$total] $name" >&2
    start=$(date +%s)
    "$@" 2>&1 | tee "$log"
    status=${PIPESTATUS[0]}
    record "$name" "$log" "$status" "$(($(date +%s) - start))"
}

# background NAME COMMAND...: starts COMMAND beside the stages that follow,
# for work that waits on the network, the disk or one core (downloads and
# installs, one Python process) while those keep both cores busy. Its output
# goes to its log only; `finish NAME` waits for it, then shows the log's end
# (all of it on failure) and records the stage with its own time.
declare -A bg_pid bg_index bg_start
background() {
    local name="$1" log
    shift
    index=$((index + 1))
    log="$(log_of "$name")"
    echo "== test.sh [$index/$total] $name: started beside the next stages (log $log)" >&2
    bg_index[$name]=$index bg_start[$name]=$(date +%s)
    ( "$@" >"$log" 2>&1; echo $? >"$log.status"; date +%s >"$log.end" ) &
    bg_pid[$name]=$!
}
finish() {
    local name="$1" log status took
    log="$(log_of "$name")"
    wait "${bg_pid[$name]}"
    status="$(cat "$log.status" 2>/dev/null || echo 1)"
    took=$(($(cat "$log.end" 2>/dev/null || date +%s) - bg_start[$name]))
    echo "== test.sh [${bg_index[$name]}/$total] $name: $([ "$status" = 0 ] && echo done || echo FAILED) in $took s" >&2
    if [ "$status" = 0 ]; then tail -n 3 "$log" >&2; else cat "$log" >&2; fi
    record "$name" "$log" "$status" "$took"
}

sum() { awk '{ s += $1 } END { print s + 0 }'; }

# What a stage's log says, in DETAIL (one line): test counts, findings, skips.
# Adds the tests' counts to `passed` and `failed`.
detail() {
    local name="$1" log="$2" status="$3" p f line
    case "$name" in
        "cargo test")
            line='s/^test result: [a-zA-Z]*\. \([0-9]*\) passed; \([0-9]*\) failed.*/'
            p=$(sed -n "${line}\\1/p" "$log" | sum)
            f=$(sed -n "${line}\\2/p" "$log" | sum)
            # A failed build runs no test: count it as one failure.
            [ "$status" = 0 ] || [ "$f" != 0 ] || f=1
            passed=$((passed + p)) failed=$((failed + f))
            DETAIL="$p passed, $f failed ($(grep -c '^test result:' "$log") test binaries)"
            ;;
        pytest)
            line=$(grep -E '^=+ .* in [0-9.]+s' "$log" | tail -n 1)
            p=$(grep -oE '[0-9]+ passed' <<<"$line" | grep -oE '[0-9]+' | sum)
            f=$(grep -oE '[0-9]+ (failed|errors?)' <<<"$line" | grep -oE '[0-9]+' | sum)
            [ "$status" = 0 ] || [ "$f" != 0 ] || f=1
            passed=$((passed + p)) failed=$((failed + f))
            DETAIL="$p passed, $f failed"
            ;;
        "fuzz smoke")
            if grep -q 'SKIPPED' "$log"; then
                DETAIL="SKIPPED: $(grep -m1 SKIPPED "$log" | sed 's/^fuzz smoke: SKIPPED, //')"
            else
                DETAIL="$(grep -c ' runs in .*, no finding' "$log") targets, 0 findings"
                [ "$status" = 0 ] || DETAIL="a finding or a failure: see $log"
            fi
            ;;
        "cross platforms")
            # "cross:   win64: 168 passed, 0 failed, in 20 test binaries (...)"
            line='s/^cross:   *\([a-z0-9_-]*\): \([0-9]*\) passed, \([0-9]*\) failed, in .*/'
            p=$(sed -n "${line}\2/p" "$log" | sum)
            f=$(sed -n "${line}\3/p" "$log" | sum)
            [ "$status" = 0 ] || [ "$f" != 0 ] || f=1
            passed=$((passed + p)) failed=$((failed + f))
            DETAIL="$(sed -n "${line}\1 \2/p" "$log" | paste -sd, | sed 's/,/, /g') passed; $(grep -c 'P_avg bit-identical' "$log") P_avg bit-identical to linux64's"
            [ "$status" = 0 ] || DETAIL="$DETAIL; see $log"
            ;;
        "Python environment")
            DETAIL="target/venv, requirements/tests.txt"
            [ "$status" = 0 ] || DETAIL="see $log"
            ;;
        "cross toolchains" | cargo-fuzz)
            DETAIL="$(grep -v '^ ' "$log" | tail -n 1 | cut -c1-100)"
            [ "$status" = 0 ] || DETAIL="see $log"
            ;;
        "leak cycles")
            DETAIL="$(grep -oE '[0-9]+ bytes lost, [0-9?]+ errors' "$log" | head -n 1) under valgrind"
            [ "$status" = 0 ] || DETAIL="see $log"
            ;;
        *) if [ "$status" = 0 ]; then DETAIL="clean"; else DETAIL="see $log"; fi ;;
    esac
    if [ "$status" != 0 ] && grep -q 'No space left on device' "$log"; then
        DETAIL="the disk was full (No space left on device; $(free_gb) GB free now); $DETAIL"
    fi
}

# Beyond the toolchains: valgrind (leak cycles) and libtbb12, the library of
# Ecos that ecospy loads (tests/python/test_ssp.py).
stage "Debian packages" bash build/debian_packages.sh valgrind libtbb12
# win64 and aarch64-linux, built and tested under wine and qemu-user; the
# darwin builds (checked as files only, never run here) would add about 5
# minutes: CROSS_PLATFORMS="win64 aarch64-linux darwin64 aarch64-darwin" adds them.
cross_platforms="${CROSS_PLATFORMS:-win64 aarch64-linux}"
# The installs, beside the first compiling stages: pip's downloads and
# unpacking, apt's (the cross toolchains, wine, qemu-user; the cross stage
# runs the same setup again, which then finds everything), cargo-fuzz's build.
background "Python environment" bash build/venv.sh tests
# shellcheck disable=SC2086 # (the platforms are words)
background "cross toolchains" bash build/cross/setup.sh --run $cross_platforms
[ "$fuzz_smoke" = 1 ] && background "cargo-fuzz" bash fuzz/smoke.sh --install-only
stage "rustfmt" cargo fmt --all -- --check
stage "clippy" cargo clippy --workspace --all-targets --quiet -- -D warnings
stage "rustdoc" env RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
stage "cargo fmu" cargo fmu

# The environment's PATH and FMI2_HEADERS must reach the later stages: made
# in the background above, then sourced in this shell (which finds it made).
finish "Python environment"
venv_ok=0
if [ "${statuses[-1]}" = ok ] && source build/venv.sh tests; then venv_ok=1; fi
python_stage() { # the Python stages need the environment
    if [ "$venv_ok" = 1 ]; then "$@"; else echo "no target/venv (its stage failed)"; return 1; fi
}
ruff_all() { ruff check python tests/python examples && ruff format --check python tests/python examples; }
stage "ruff" python_stage ruff_all

finish "cross toolchains"
stage "cross platforms" env CROSS_PLATFORMS="$cross_platforms" bash build/cross/test.sh
# The later stages' builds take about 2 GB more. Short of that (and a
# margin), the other platforms' test builds go: nothing later uses them, and
# the next run builds them again (about 5 minutes).
if awk -v f="$(free_gb)" 'BEGIN { exit !(f < 3) }'; then
    echo "test.sh: $(free_gb) GB free: removing the other platforms' test builds (target/cross/build/*/debug)" >&2
    rm -rf target/cross/build/*/debug
    echo "test.sh: $(free_gb) GB free" >&2
fi
stage "cargo test" cargo test --workspace
stage "leak cycles" bash build/valgrind_cycles.sh
if [ "$fuzz_smoke" = 1 ]; then
    # The fuzz targets' build and their runs beside pytest, which keeps one
    # core busy.
    finish "cargo-fuzz"
    background "fuzz smoke" env FUZZ_SECONDS=15 bash fuzz/smoke.sh
fi
stage "pytest" python_stage python -m pytest tests/python
[ "$fuzz_smoke" = 1 ] && finish "fuzz smoke"

echo >&2
echo "== test.sh summary (logs in $logs/)" >&2
bad=0
for i in "${!names[@]}"; do
    printf '  %-7s %-19s %7s  %s\n' "${statuses[$i]}" "${names[$i]}" "${times[$i]}" "${details[$i]}"
    [ "${statuses[$i]}" = ok ] || bad=1
done
echo "tests: $passed passed, $failed failed"
echo "disk: target/ takes $(du -sk target | awk '{ printf "%.1f", $1 / 1048576 }') GB; $(free_gb) GB free"
exit "$bad"
