#!/usr/bin/env bash
# Installs a build tree into a scratch prefix (cmake --install), builds the
# out-of-tree example examples/cpp_navigator against it (find_package(skyherd)),
# and checks the result: the example plugin, run by the installed skyherd, and
# the example's own program driving a Simulation, both give the built-in
# centroid's trajectory bit for bit; the installed Python package imports.
#   scripts/test_install.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/skyherd_install.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
PREFIX="$WORK/prefix"
cmake --install "$BUILD" --prefix "$PREFIX" >/dev/null
cmake -S examples/cpp_navigator -B "$WORK/example" -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$WORK/example" -j2 >/dev/null

SKYHERD="$PREFIX/bin/skyherd"
SETS=(--set duration=40)
"$SKYHERD" run scenarios/paper_dispersed.yaml --out "$WORK/centroid" -q "${SETS[@]}" --set navigator.type=centroid >/dev/null
"$SKYHERD" run scenarios/paper_dispersed.yaml --out "$WORK/plugin" -q "${SETS[@]}" \
  --set navigator.type=plugin --set navigator.plugin.path="$WORK/example/centroid_plugin.so" >/dev/null
"$WORK/example/drive_simulation" scenarios/paper_dispersed.yaml "$WORK/driven.csv" duration=40 \
  navigator.type=plugin navigator.plugin.path="$WORK/example/centroid_plugin.so" >/dev/null
cmp "$WORK/centroid/trajectory.csv" "$WORK/plugin/trajectory.csv"
cmp "$WORK/centroid/events.csv" "$WORK/plugin/events.csv"
cmp "$WORK/centroid/trajectory.csv" "$WORK/driven.csv"

# The installed Python package, from its site-packages, outside the tree.
PY=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$BUILD/CMakeCache.txt" 2>/dev/null || true)
if [ -n "$PY" ] && [ -d "$PREFIX/lib" ]; then
  SITE=$(find "$PREFIX/lib" -maxdepth 3 -type d -name site-packages | head -1)
  if [ -n "$SITE" ]; then
    (cd "$WORK" && PYTHONPATH="$SITE" "$PY" -c "import skyherd, skyherd.env; print('installed package:', skyherd.__file__)")
  fi
fi
echo "the installed plugin's run, its events and the driven Simulation equal the built-in centroid's"
echo "test_install: 3 passed, 0 failed"
