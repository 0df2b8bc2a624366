#!/usr/bin/env bash
# Measures `skyherd audit` at 10,000 agents x 1,000 samples (bench/bench_audit.cpp):
# the Auditor fed directly, the CSV reader alone, and reader + Auditor on a
# trajectory.csv-format file (about 2 GB, generated to $TMPDIR first, not timed,
# removed after) and on a t,agent,x,y,z-only file. One case per process, so each
# peak RSS is that case's own. Usage: scripts/bench_audit.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
bench="$dir/bench/skyherd_bench"
if [ ! -x "$bench" ]; then
  echo "bench_audit: $bench not found; build first (scripts/build.sh $dir)" >&2
  exit 1
fi
for f in 'BM_AuditFeed/agents:10000/samples:100/' \
         'BM_AuditFeed/agents:10000/samples:1000/' \
         'BM_AuditCsvParseOnly/agents:10000/samples:1000/' \
         'BM_AuditCsv/agents:10000/samples:1000/minimal:0/profiles:1/' \
         'BM_AuditCsv/agents:10000/samples:1000/minimal:1/profiles:1/'; do
  "$bench" --benchmark_filter="$f" 2>/dev/null | grep '^BM_'
done
