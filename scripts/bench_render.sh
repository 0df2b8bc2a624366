#!/usr/bin/env bash
# Measures rendering (docs/render.md, "Speed"): render + encode at 1280x720 with
# 15 and 1,000 agents, render only, and the RGBA pipe for comparison
# (bench/bench_render.cpp, medians of 3), then the paper scenario's full 200 s
# video end to end through the CLI: recorded (`skyherd render`) and live
# (`skyherd run --video`), 3 times each, median wall time.
# Usage: scripts/bench_render.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
bench="$dir/bench/skyherd_bench"
exe="$dir/skyherd"
if [ ! -x "$bench" ] || [ ! -x "$exe" ]; then
  echo "bench_render: $bench or $exe not found; build first (scripts/build.sh $dir)" >&2
  exit 1
fi
"$bench" --benchmark_filter='BM_Render' 2>/dev/null | grep -E '^BM_.*median' || true

if ! "$exe" render --help >/dev/null 2>&1; then
  echo "bench_render: skyherd render not available in $exe; CLI timings skipped" >&2
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); awk "BEGIN {print $t1 - $t0}"; }
full=(--set goal.stop_when_all_in=false -q)
"$exe" run scenarios/paper_dispersed.yaml --out "$tmp/run" "${full[@]}" >/dev/null
rec=$(for i in 1 2 3; do seconds "$exe" render "$tmp/run" --no-plots -q --overwrite; done | median)
live=$(for i in 1 2 3; do seconds "$exe" run scenarios/paper_dispersed.yaml --out "$tmp/live" --overwrite --video "${full[@]}"; done | median)
sim=$(for i in 1 2 3; do seconds "$exe" run scenarios/paper_dispersed.yaml --out "$tmp/sim" --overwrite "${full[@]}"; done | median)
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
  "$tmp/run/video.mp4")
echo "paper scenario, full 200 s, default render settings ($frames frames):"
echo "  skyherd render RUN_DIR --no-plots          median ${rec} s"
echo "  skyherd run --video (simulate + render)    median ${live} s"
echo "  skyherd run (simulate only)                median ${sim} s"
