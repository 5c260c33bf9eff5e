#!/usr/bin/env bash
# cargo's runner for aarch64-unknown-linux-gnu (build/cross/test.sh sets it
# as CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER): runs an aarch64 Linux
# program under Debian's qemu-user, with the aarch64 glibc of
# libc6-dev-arm64-cross (/usr/aarch64-linux-gnu) as its root for the loader.
#
# A program that starts itself again (a test that checks a child process)
# cannot exec an aarch64 binary here, as this machine has no binfmt_misc
# entry for qemu: FMU_TEST_RUNNER names this script to such a test, which
# then starts its child through it.
set -euo pipefail
qemu="$(command -v qemu-aarch64 || true)"
if [ -z "$qemu" ] || [ ! -d /usr/aarch64-linux-gnu/lib ]; then
    echo "build/cross/qemu.sh: no qemu-aarch64 or no /usr/aarch64-linux-gnu: run bash build/cross/setup.sh --run aarch64-linux" >&2
    exit 1
fi
export QEMU_LD_PREFIX=/usr/aarch64-linux-gnu
export FMU_TEST_RUNNER="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/qemu.sh"
exec "$qemu" "$@"
