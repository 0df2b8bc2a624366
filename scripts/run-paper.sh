#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds, and runs the paper's
# scenario headless. Outputs go to runs/paper_dispersed/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build
out=${1:-runs/paper_dispersed}
# Exit status 4: the run and its data files are complete but the video could
# not be made (docs/render.md, "Errors"): still draw the figures, then fail.
# --overwrite: a second run-paper.sh replaces the earlier run directory (only
# one skyherd wrote; anything else at $out is refused, exit 2).
status=0
build/skyherd run scenarios/paper_dispersed.yaml --out "$out" --overwrite --video || status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 4 ]; then exit "$status"; fi
# The paper's figures (distance to goal, trajectories top/side, minimum distances).
build/skyherd render "$out" --no-video -q
exit "$status"
