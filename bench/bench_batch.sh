#!/usr/bin/env bash
# Batch throughput: runs per minute of `skyherd batch` on sweeps/bench.yaml
# (12 dwa runs) at -j 1 and -j 2, the median of 3 repetitions each, and the
# ratio. On 2 free cores the ratio should be at least 1.8.
#
#   bench/bench_batch.sh                      # uses build/skyherd
#   SKYHERD_BIN=path/to/skyherd bench/bench_batch.sh
#   BENCH_REPS=5 BENCH_JOBS="1 2 4" bench/bench_batch.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SKYHERD_BIN:-$root/build/skyherd}
reps=${BENCH_REPS:-3}
jobs_list=${BENCH_JOBS:-1 2}
sweep=$root/sweeps/bench.yaml
[ -x "$bin" ] || { echo "bench_batch: no skyherd at $bin (build first or set SKYHERD_BIN)" >&2; exit 1; }
scratch=$(mktemp -d /tmp/skyherd_bench_batch.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
runs=$("$bin" batch "$sweep" --out "$scratch/x" --dry-run | sed -n 's/^sweep [^:]*: \([0-9]*\) runs.*/\1/p')
echo "bench_batch: $runs runs of $sweep, $reps repetitions, $(nproc) cores"
declare -A median
for j in $jobs_list; do
  times=()
  for ((r = 0; r < reps; r++)); do
    out=$scratch/j$j-$r
    t0=$(date +%s.%N)
    "$bin" batch "$sweep" --out "$out" -j "$j" -q --no-plots >/dev/null
    t1=$(date +%s.%N)
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')")
    rm -rf "$out"
  done
  m=$(printf '%s\n' "${times[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
  median[$j]=$m
  awk -v j="$j" -v m="$m" -v n="$runs" -v all="${times[*]}" \
    'BEGIN { printf "  -j %s: %.2f s (median of %s), %.1f runs/minute\n", j, m, all, 60 * n / m }'
done
first=${jobs_list%% *}
for j in $jobs_list; do
  [ "$j" = "$first" ] && continue
  awk -v a="${median[$first]}" -v b="${median[$j]}" -v j="$j" -v f="$first" \
    'BEGIN { printf "  speed-up -j %s over -j %s: %.2fx\n", j, f, a / b }'
done
