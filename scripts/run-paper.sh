#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds, and runs the paper's
# scenario headless. Outputs go to runs/paper_dispersed/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build
out=${1:-runs/paper_dispersed}
build/skyherd run scenarios/paper_dispersed.yaml --out "$out" --video
# The paper's figures (distance to goal, trajectories top/side, minimum distances).
build/skyherd render "$out" --no-video -q
