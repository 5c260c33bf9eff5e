#!/usr/bin/env bash
# The FMUs' other platforms, tested on each (build/test.sh runs this after
# `cargo fmu`, before the linux64 suites, which then run on the FMUs this
# writes):
#
#  1. build/cross/setup.sh --run: Debian's cross gcc, wine64 and qemu-user,
#     the std's source (Debian's rust-src), zig for darwin (PyPI);
#  2. `cargo fmu --platforms all`: every FMU with its binaries for linux64,
#     win64, aarch64-linux, darwin64 (universal x86_64 + arm64) and
#     aarch64-darwin, each checked as a file (format, architecture, exactly
#     linux64's exports, the libraries it needs; Mach-O: minimum macOS,
#     install name, code signature);
#  3. the Rust test suites as `cargo test --target x86_64-pc-windows-gnu`
#     under wine (all of the workspace's) and `--target
#     aarch64-unknown-linux-gnu` under qemu-user (the conformance suite of
#     every FMU, the caught panics, the FMI API, the extensions, the
#     physics' closed forms: the crates' own unit tests are left to linux64
#     and win64);
#  4. tests/c/fmu_loader.c (tests/c/harness.c on a loaded binary) built with
#     each platform's C compiler and run on the binary from the packaged
#     BallScrewEHSA.fmu: the headline case, 20 s at 1 ms; each platform's
#     P_avg must be the linux64 binary's, bit for bit or within 1e-12
#     relative.
#
# darwin binaries are built and checked, never run: nothing here runs macOS.
#
# CROSS_PLATFORMS (default "win64 aarch64-linux darwin64 aarch64-darwin")
# names the platforms besides linux64; the run prints which it covers.
#
# The test builds use the dev profile without debug info; for aarch64 with
# opt-level 1 (CROSS_TEST_OPT_LEVEL): the std is built from source with the
# tests' profile, and unoptimised code under qemu made the suites take 9
# minutes instead of under one. Debug assertions and overflow checks stay on.
#
# Every step prints one line with its time; the whole output of a failed
# step is printed. Exits nonzero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/../.."
root="$PWD"
source build/venv.sh
target_dir="${CARGO_TARGET_DIR:-$root/target}"
work="$target_dir/cross/test"
mkdir -p "$work"
start=$SECONDS
step() { echo "cross: $* ($((SECONDS - start)) s)"; }
fail() { echo "cross: FAILED: $1" >&2; [ -n "${2:-}" ] && [ -f "$2" ] && { cat "$2" >&2; echo "(log: $2)" >&2; }; exit 1; }
# timed WHAT LOG COMMAND...: runs COMMAND into LOG, then one line with its
# wall-clock and CPU time (the builds' CPU time is what a busier or an idler
# machine does not change).
timed() {
    local what=$1 log=$2 wall user sys
    shift 2
    local TIMEFORMAT="%R %U %S"
    { time "$@" >"$log" 2>&1; } 2>"$log.time" || fail "$what" "$log"
    read -r wall user sys <"$log.time"
    step "$what: ${wall%.*} s wall, $(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.0f", u + s }') s CPU"
}

# The platforms besides linux64 (CROSS_PLATFORMS, default all four).
read -r -a platforms <<<"${CROSS_PLATFORMS:-win64 aarch64-linux darwin64 aarch64-darwin}"
runnable=()
for p in "${platforms[@]}"; do
    case "$p" in
    win64 | aarch64-linux) runnable+=("$p") ;;
    darwin64 | aarch64-darwin) ;;
    *) fail "unknown platform $p in CROSS_PLATFORMS (win64 aarch64-linux darwin64 aarch64-darwin)" ;;
    esac
done
step "platforms: linux64 ${platforms[*]} (tested here: linux64 ${runnable[*]})"

timed "setup" "$work/setup.log" bash build/cross/setup.sh --run "${platforms[@]}"
sed 's/^/  /' "$work/setup.log"

if printf '%s\n' "${runnable[@]}" | grep -qx win64; then
    # One wineserver for every Windows program of this run: each program
    # would start its own, and one starting while the last one's server
    # shuts down fails ("wine client error: recvmsg: Connection reset").
    export WINEPREFIX="$target_dir/cross/wine/prefix" WINEDEBUG=-all
    /usr/lib/wine/wineserver -w # until a server still running (wineboot's) is gone
    /usr/lib/wine/wineserver -p || fail "cannot start a persistent wineserver for $WINEPREFIX"
    trap '/usr/lib/wine/wineserver -k 2>/dev/null || true' EXIT
fi

list="$(printf ',%s' linux64 "${platforms[@]}")"
timed "cargo fmu --platforms ${list#,}" "$work/fmu.log" cargo fmu --platforms "${list#,}"
grep -E '^cargo fmu: (built|[A-Za-z]+ [a-z0-9_]+-)' "$work/fmu.log" | sed 's/^/  /'
# fmpy validates each multi-platform FMU and sees its platforms; each FMI 3.0
# FMU carries the same binaries, thin, under its platform tuples.
python - "${list#,}" "$target_dir"/fmu/*.fmu "$target_dir"/fmu/fmi3/*.fmu <<'EOF' || fail "fmpy on the multi-platform FMUs"
import sys, zipfile
import fmpy
from fmpy.validation import validate_fmu
folders = set(sys.argv[1].split(","))
fmpy_names = {"linux64", "win64", "darwin64"} & (folders | ({"darwin64"} if "aarch64-darwin" in folders else set()))
tuples_of = {"linux64": ["x86_64-linux"], "win64": ["x86_64-windows"], "aarch64-linux": ["aarch64-linux"],
             "darwin64": ["x86_64-darwin", "aarch64-darwin"], "aarch64-darwin": ["aarch64-darwin"]}
fmi2_folder = {"x86_64-linux": "linux64", "x86_64-windows": "win64"}
tuples = {t for f in folders for t in tuples_of[f]}
fmi2 = {}
for fmu in sys.argv[2:]:
    fmi3 = "/fmi3/" in fmu
    problems = validate_fmu(fmu)
    archive = zipfile.ZipFile(fmu)
    binaries = {n.split("/")[1]: archive.read(n) for n in archive.namelist()
                if n.startswith("binaries/") and n.count("/") == 2}
    platforms = fmpy.supported_platforms(fmu)
    name = fmu.rsplit("/", 1)[-1]
    print(f"cross:   {'FMI 3.0 ' if fmi3 else ''}{name}: binaries/{{{','.join(sorted(binaries))}}}, "
          f"fmpy: {problems or 'valid'}, supported {platforms}")
    assert problems == [], problems
    if not fmi3:
        assert set(binaries) == folders, binaries.keys()
        assert fmpy_names <= set(platforms), platforms
        fmi2[name] = binaries
        continue
    assert set(binaries) == tuples, binaries.keys()
    # The thin binaries are the FMI 2.0 FMU's (darwin64's file holds both darwin slices).
    for platform_tuple, data in binaries.items():
        folder = fmi2_folder.get(platform_tuple, platform_tuple)
        if folder in fmi2[name]:
            assert data == fmi2[name][folder], f"{name}: {platform_tuple} is not binaries/{folder}'s file"
        else:
            assert data in fmi2[name]["darwin64"], f"{name}: {platform_tuple} is no slice of darwin64's"
EOF

# The test suites: fmu-packager is a host program (it builds and loads this
# machine's binaries); examples and doctests are left to the linux64 run.
# Without debug info, and incremental compilation off, as CI builds once.
# The packager binary `cargo fmu` built is run as it is: through `cargo fmu`
# these settings would rebuild it and its dependencies for each platform
# (2.9 min in all, at opt-level 1 for aarch64).
cargo build --quiet -p fmu-packager || fail "cargo build -p fmu-packager"
packager="$target_dir/debug/fmu-packager"
export CARGO_INCREMENTAL=0 CARGO_PROFILE_DEV_DEBUG=0
for platform in "${runnable[@]}"; do
    # Unoptimised code runs at full speed under wine; under qemu-user it made
    # the suites take 9 minutes, and opt-level 1 takes one.
    level=0
    # Each selection is one cargo test run: win64 runs every suite of the
    # workspace (the FMU importers' platform), aarch64-linux what depends on
    # the platform: every FMU's conformance suite, the FFI's caught panics
    # (unwinding), the FMI API and the extensions through it, the physics'
    # closed forms, and below the C harness's bit-for-bit P_avg. The crates'
    # own unit tests (the solvers' internals: 104 s of the 550 s under qemu,
    # build and run) run on linux64 and win64. tests/importer's
    # fmu-runner (crates.io, 0.4.4) predates FMI 2.0.4: on aarch64 it would
    # open binaries/linux64 (x86_64), not aarch64-linux.
    selections=("--tests --workspace --exclude fmu-packager")
    if [ "$platform" = aarch64-linux ]; then
        level="${CROSS_TEST_OPT_LEVEL:-1}"
        selections=("-p fmu_conformance --tests" "-p fmu_framework --test caught_panics"
            "-p ballscrew_ehsa --test fmi_api --test extensions" "-p ehsa_physics --test physics")
    fi
    log="$work/test-$platform.log"
    : >"$log"
    for selection in "${selections[@]}"; do
        # (word splitting of the selection is meant)
        # shellcheck disable=SC2086
        CARGO_PROFILE_DEV_OPT_LEVEL=$level timed "cargo test on $platform (opt-level $level): ${selection}" "$log.part" \
            "$packager" --platforms "$platform" --cargo test --no-fail-fast $selection
        cat "$log.part" >>"$log"
    done
    passed=$(awk '/^test result:/ { p += $4 } END { print p + 0 }' "$log")
    failed=$(awk '/^test result:/ { f += $6 } END { print f + 0 }' "$log")
    suites=$(grep -c '^test result:' "$log" || true)
    step "  $platform: $passed passed, $failed failed, in $suites test binaries"
done
unset CARGO_INCREMENTAL CARGO_PROFILE_DEV_DEBUG

step "C harness on the packaged BallScrewEHSA binaries"
unpacked="$work/BallScrewEHSA"
rm -rf "$unpacked"
python -m zipfile -e "$target_dir/fmu/BallScrewEHSA.fmu" "$unpacked"
read -r guid vr_p_avg vr_m < <(python - "$unpacked/modelDescription.xml" <<'EOF'
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
vr = {v.get("name"): v.get("valueReference") for v in root.iter("ScalarVariable")}
print(root.get("guid"), vr["P_avg"], vr["m"])
EOF
)
cflags=(-std=c99 -Wall -Wextra -Werror -pedantic -O2 -I build -I "$FMI2_HEADERS" -I tests/c)
declare -A bits
for platform in linux64 "${runnable[@]}"; do
    case "$platform" in
    linux64) cc=(cc); libs=(-ldl); exe="$work/fmu_loader-$platform"; run=(); library=BallScrewEHSA.so ;;
    win64) cc=(x86_64-w64-mingw32-gcc); libs=(); exe="$work/fmu_loader-$platform.exe"; run=(build/cross/wine.sh); library=BallScrewEHSA.dll ;;
    aarch64-linux) cc=(aarch64-linux-gnu-gcc); libs=(-ldl); exe="$work/fmu_loader-$platform"; run=(build/cross/qemu.sh); library=BallScrewEHSA.so ;;
    esac
    "${cc[@]}" "${cflags[@]}" -o "$exe" tests/c/fmu_loader.c "${libs[@]}" >"$work/cc-$platform.log" 2>&1 ||
        fail "tests/c/fmu_loader.c does not compile with ${cc[*]}" "$work/cc-$platform.log"
    log="$work/harness-$platform.log"
    "${run[@]}" "$exe" "$unpacked/binaries/$platform/$library" "$guid" "$vr_p_avg" "$vr_m" >"$log" 2>&1 ||
        fail "the C harness on binaries/$platform/$library" "$log"
    grep -q '^all checks passed' "$log" || fail "the C harness on binaries/$platform/$library did not finish" "$log"
    # (wine's console ends lines with CR LF)
    bits[$platform]=$(tr -d '\r' <"$log" | sed -n 's/^P_avg_bits //p')
    p_avg=$(tr -d '\r' <"$log" | sed -n 's/^P_avg //p')
    step "  $platform: $(tr -d '\r' <"$log" | grep '^exports'), P_avg = $p_avg W (bits ${bits[$platform]}), all checks passed"
done
for platform in "${runnable[@]}"; do
    python - "${bits[linux64]}" "${bits[$platform]}" "$platform" <<'EOF' || fail "P_avg of $platform differs from linux64's"
import struct, sys
ref, got = (struct.unpack(">d", bytes.fromhex(b))[0] for b in sys.argv[1:3])
same = sys.argv[1] == sys.argv[2]
close = abs(got - ref) <= 1e-12 * abs(ref)
print(f"cross:   {sys.argv[3]} P_avg {'bit-identical to' if same else 'within 1e-12 of' if close else 'DIFFERS from'} linux64's"
      + ("" if same else f" ({got!r} vs {ref!r}, {abs(got - ref) / abs(ref):.1e} relative)"))
sys.exit(0 if close else 1)
EOF
done
step "done"
