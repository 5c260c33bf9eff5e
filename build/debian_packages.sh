#!/usr/bin/env bash
# Makes sure the Debian packages named as arguments are installed: the missing
# ones are installed with apt-get when this runs as root (CI does); otherwise it
# stops with the apt-get command to run. A missing package is never skipped.
#
#   bash build/debian_packages.sh valgrind libtbb12
#
# LOG (default target/debian_packages.log) keeps apt-get's output.
set -euo pipefail
log="${LOG:-$(cd "$(dirname "$0")/.." && pwd)/target/debian_packages.log}"
missing=()
for d in "$@"; do
    dpkg-query -W -f='${Status}\n' "$d" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$d")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "Debian packages: $* installed"
    exit 0
fi
install="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
    echo "missing Debian packages: ${missing[*]}; install them with: sudo apt-get update && sudo $install" >&2
    exit 1
fi
mkdir -p "$(dirname "$log")"
echo "Debian packages: apt-get install ${missing[*]} (log: $log)"
apt-get update -qq >"$log" 2>&1 || { cat "$log" >&2; echo "apt-get update failed; then run: $install" >&2; exit 1; }
DEBIAN_FRONTEND=noninteractive $install -qq >>"$log" 2>&1 ||
    { cat "$log" >&2; echo "$install failed (log: $log)" >&2; exit 1; }
echo "Debian packages: $* installed"
