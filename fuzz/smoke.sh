#!/usr/bin/env bash
# Fuzz smoke run for CI: each libFuzzer target for a few seconds on one core
# (FUZZ_SECONDS, default 15), from the regression inputs. Needs the nightly
# toolchain; installs cargo-fuzz from crates.io if it is missing. Without
# nightly it says so and skips (exit 0), unless FUZZ_REQUIRED=1.
# A finding fails the run and leaves its input in fuzz/artifacts/<target>/:
# replay it with `FUZZ_INPUT=<file> cargo test --test fuzz_regressions one_input -- --ignored`,
# and once fixed keep it in fuzz/regressions/<target>/.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${FUZZ_SECONDS:-15}"
if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
    echo "fuzz smoke: SKIPPED, no nightly toolchain (rustup toolchain install nightly)" >&2
    [ "${FUZZ_REQUIRED:-0}" = 1 ] && exit 1
    exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "fuzz smoke: installing cargo-fuzz" >&2
    cargo +nightly install --locked cargo-fuzz
fi
for target in deserialize_state call_sequence; do
    mkdir -p "corpus/$target"
    echo "fuzz smoke: $target for $seconds s" >&2
    cargo +nightly fuzz run "$target" "corpus/$target" "regressions/$target" -- \
        -max_total_time="$seconds" -jobs=1 -workers=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
done
