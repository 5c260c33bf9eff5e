#!/usr/bin/env bash
# Fuzz smoke run for CI: every libFuzzer target that `cargo fuzz list` names
# (one per model crate, named after it: fuzz/fuzz_targets/<crate>.rs) for a
# few seconds on one core (FUZZ_SECONDS, default 15), FUZZ_JOBS (default 2)
# at a time, seeded with its model's regression inputs. Prints one line per
# target on stdout. libFuzzer's output
# goes to fuzz/artifacts/<target>/smoke.log (the build's to
# fuzz/artifacts/smoke-build.log) and is printed, on stderr, only on failure.
#
# Needs the nightly toolchain: without it, says so and skips (exit 0), unless
# FUZZ_REQUIRED=1. If `cargo fuzz` is missing it installs cargo-fuzz from
# crates.io (`cargo +nightly install --locked cargo-fuzz`, which puts the
# `cargo-fuzz` binary in $CARGO_HOME/bin, by default ~/.cargo/bin), says so in
# one line and keeps cargo's output in fuzz/artifacts/install.log.
#
# A target's input is one byte that picks the function of
# fmu_conformance::fuzz (even: deserialize_state, 1 mod 4: call_sequence,
# 3 mod 4: fmi3_call_sequence) and that
# function's input. The regression inputs are kept per model and function,
# without that byte, in fuzz/regressions/<modelIdentifier>/<function>/ (the
# suite's fuzz_regressions test replays them); this script adds the byte
# back to seed the fuzzer with them.
#
# A finding fails the run and leaves its input in fuzz/artifacts/<target>/.
# Replay it outside the fuzzer with
#   FUZZ_INPUT=fuzz/artifacts/<target>/crash-... cargo test -p fmu_conformance --test <target> fuzz_regressions
# and, once fixed, keep it as a regression, without its first byte:
#   tail -c +2 <file> > fuzz/regressions/<modelIdentifier>/<function>/<what_it_found>
#
# `bash fuzz/smoke.sh --install-only` does only the nightly check and the
# install of cargo-fuzz (build/test.sh runs it in the background early on).
set -uo pipefail
cd "$(dirname "$0")"
seconds="${FUZZ_SECONDS:-15}"
install_only=0
case "${1:-}" in
    --install-only) install_only=1 ;;
    "") ;;
    *) echo "usage: bash fuzz/smoke.sh [--install-only]" >&2; exit 2 ;;
esac

# The regression folder of a target: its crate's modelIdentifier.
model_of() {
    # The target's model identifier, from its crate's committed description
    # (the root crate is BallScrewEHSA's; the others live under models/).
    local description="../models/$1/modelDescription/modelDescription.xml"
    [ "$1" = ballscrew_ehsa ] && description="../modelDescription/modelDescription.xml"
    [ -f "$description" ] || return 1
    sed -n 's/.*modelIdentifier="\([^"]*\)".*/\1/p' "$description" | head -n 1
}

if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
    echo "fuzz smoke: SKIPPED, no nightly toolchain (rustup toolchain install nightly)" >&2
    [ "${FUZZ_REQUIRED:-0}" = 1 ] && exit 1
    exit 0
fi
mkdir -p artifacts
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "fuzz smoke: installing cargo-fuzz from crates.io into ${CARGO_HOME:-~/.cargo}/bin" \
        "(cargo +nightly install --locked cargo-fuzz, a few minutes; log fuzz/artifacts/install.log)" >&2
    if ! cargo +nightly install --locked cargo-fuzz >artifacts/install.log 2>&1; then
        echo "fuzz smoke: FAILED, installing cargo-fuzz failed (fuzz/artifacts/install.log):"
        tail -n 30 artifacts/install.log >&2
        exit 1
    fi
    echo "fuzz smoke: installed $(cargo +nightly fuzz --version 2>&1)" >&2
fi
if [ "$install_only" = 1 ]; then
    echo "fuzz smoke: $(cargo +nightly fuzz --version 2>&1) is there"
    exit 0
fi

if ! cargo +nightly fuzz build >artifacts/smoke-build.log 2>&1; then
    echo "fuzz smoke: the targets do not build (fuzz/artifacts/smoke-build.log):"
    cat artifacts/smoke-build.log >&2
    exit 1
fi

if ! targets="$(cargo +nightly fuzz list)" || [ -z "$targets" ]; then
    echo "fuzz smoke: FAILED, \`cargo fuzz list\` names no target"
    exit 1
fi
# fuzz_one TARGET: one target's run; its line goes to artifacts/TARGET/smoke.result,
# its status is the run's.
fuzz_one() {
    local target="$1" model seeds function byte file log status runs finding
    local result="artifacts/$target/smoke.result"
    mkdir -p "artifacts/$target"
    if ! model="$(model_of "$target")"; then
        echo "fuzz smoke: $target: FAILED, no modelIdentifier for it in model_of in fuzz/smoke.sh" >"$result"
        return 1
    fi
    # The regressions, with the byte that picks their function.
    seeds="target/smoke-seeds/$target"
    rm -rf "$seeds"
    mkdir -p "$seeds" "corpus/$target"
    for function in deserialize_state call_sequence fmi3_call_sequence; do
        case "$function" in
            deserialize_state) byte='\000' ;;
            call_sequence) byte='\001' ;;
            *) byte='\003' ;;
        esac
        for file in "regressions/$model/$function"/*; do
            [ -f "$file" ] || continue
            { printf "$byte"; cat "$file"; } >"$seeds/$function-$(basename "$file")"
        done
    done
    log="artifacts/$target/smoke.log"
    cargo +nightly fuzz run "$target" "corpus/$target" "$seeds" -- \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 >"$log" 2>&1
    status=$?
    runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
    if [ "$status" = 0 ]; then
        echo "fuzz smoke: $target: ${runs:-?} runs in $seconds s, no finding" >"$result"
    else
        finding="$(sed -n 's/.*Test unit written to //p' "$log" | tail -n 1)"
        echo "fuzz smoke: $target: FAILED (exit $status) after ${runs:-?} runs${finding:+, input $finding}; log fuzz/$log:" >"$result"
    fi
    return "$status"
}

# libFuzzer runs on one core: FUZZ_JOBS (default 2, the machines' cores) targets at a time.
# The lines come in the targets' order once all have run.
jobs="${FUZZ_JOBS:-2}"
for target in $targets; do
    rm -f "artifacts/$target/smoke.result"
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    fuzz_one "$target" &
done
wait
failed=0
for target in $targets; do
    result="artifacts/$target/smoke.result"
    if [ -f "$result" ] && grep -q ', no finding$' "$result"; then
        cat "$result"
    else
        [ -f "$result" ] && cat "$result" || echo "fuzz smoke: $target: FAILED, it left no result"
        [ -f "artifacts/$target/smoke.log" ] && cat "artifacts/$target/smoke.log" >&2
        failed=1
    fi
done
exit "$failed"
