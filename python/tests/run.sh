#!/usr/bin/env bash
# The ctest "python" test: installs the package, with the module this build
# tree just built (NVIS_EXTENSION: pip compiles nothing), into a venv of the
# build tree made from Debian's Python with its site packages (NumPy,
# Hypothesis, pytest), then runs the pytest suite there.
# Usage: run.sh PYTHON WORK_DIR MODULE_FILE
set -euo pipefail
python="$1"
work="$2"
module="$3"
here="$(cd "$(dirname "$0")" && pwd)"
venv="$work/venv"
if [ ! -x "$venv/bin/python" ]; then
  "$python" -m venv --system-site-packages "$venv"
fi
NVIS_EXTENSION="$module" "$venv/bin/pip" install --quiet --no-build-isolation --no-index --no-deps \
  --force-reinstall "$here/.."
cd "$work"
exec "$venv/bin/python" -m pytest -q -p no:cacheprovider "$here"
