#!/usr/bin/env bash
# cargo's runner for x86_64-pc-windows-gnu (build/cross/test.sh sets it as
# CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER): runs a Windows program under
# Debian's wine64 in the project's Wine prefix, which build/cross/setup.sh
# --run win64 makes (target/cross/wine/prefix, with the test-only
# bcryptprimitives.dll of build/cross/bcryptprimitives.c).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
export WINEPREFIX="${WINEPREFIX:-$root/target/cross/wine/prefix}"
export WINEDEBUG="${WINEDEBUG:--all}"
wine=/usr/lib/wine/wine64
if [ ! -x "$wine" ] || [ ! -f "$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll" ]; then
    echo "build/cross/wine.sh: no $wine or no Wine prefix $WINEPREFIX: run bash build/cross/setup.sh --run win64" >&2
    exit 1
fi
exec "$wine" "$@"
