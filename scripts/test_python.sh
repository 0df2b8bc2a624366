#!/usr/bin/env bash
# The Python package's tests (python/tests, pytest from python3-pytest),
# against a build tree (default build/): scripts/test.sh calls it after ctest.
#   scripts/test_python.sh [BUILD_DIR] [pytest args...]
# The interpreter is the one the build found (CMake's Python3_EXECUTABLE:
# the python3 whose `import numpy` works), so a python3 first on PATH without
# numpy does not get in the way.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
shift || true
PY=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$BUILD/CMakeCache.txt" 2>/dev/null || true)
if [ -z "$PY" ] || [ ! -f "$BUILD/python/skyherd/__init__.py" ]; then
  echo "test_python.sh: $BUILD has no Python package (configure with pybind11-dev, python3-dev, python3-numpy installed)" >&2
  exit 1
fi
export SKYHERD_BUILD_DIR="$PWD/$BUILD"
export PYTHONPATH="$PWD/$BUILD/python${PYTHONPATH:+:$PYTHONPATH}"
exec "$PY" -m pytest -q -p no:cacheprovider python/tests "$@"
