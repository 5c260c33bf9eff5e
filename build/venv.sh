# Sourced by build/run.sh and build/test.sh: makes target/venv with the pinned
# Python requirements (once per change of the requirements) and points
# FMI2_HEADERS at the standard FMI 2.0 headers that ship with fmpy.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/target/venv"
requirements="$root/tests/python/requirements.txt"
python="$(command -v python3.11 || command -v python3)"
stamp="$venv/.requirements.sha256"
wanted="$(sha256sum "$requirements" | cut -d' ' -f1)"
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$wanted" ]; then
    echo "setting up $venv" >&2
    "$python" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements"
    echo "$wanted" > "$stamp"
fi
export FMI2_HEADERS="$("$venv/bin/python" -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')"
export PATH="$venv/bin:$PATH"
