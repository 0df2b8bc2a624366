#!/usr/bin/env bash
# Submits a skyherd sweep to Slurm as a job array of N shards and a merge job
# that starts when every shard has succeeded (--dependency=afterok). See
# docs/slurm.md.
#
#   scripts/slurm/submit_sweep.sh [-n SHARDS] [-c CPUS_PER_SHARD] [-b SKYHERD]
#                                 [-- SBATCH_ARGS...] SWEEP.yaml OUT
#
#   -n SHARDS   array tasks (default 4)
#   -c CPUS     CPUs per task; the task runs that many runs at once (default 1)
#   -b SKYHERD  the skyherd executable (default: build/skyherd of this checkout,
#               else skyherd on PATH); it must be reachable from the nodes
#   SBATCH_ARGS passed to both sbatch calls (e.g. -p batch --time=02:00:00 -A proj)
#
# OUT/shard-I/ hold the shards, OUT/logs/ the job logs; the merge writes
# OUT/results.csv, summary.csv, summary.md, plots/ and OUT/runs/. Prints the
# job ids, the last two lines as SKYHERD_ARRAY_JOB=ID and SKYHERD_MERGE_JOB=ID.
# Submitting again with the same arguments resumes: shards skip finished runs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shards=4
cpus=1
bin=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    -n) shards=$2; shift 2 ;;
    -c) cpus=$2; shift 2 ;;
    -b) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    --) shift; while [ $# -gt 2 ]; do extra+=("$1"); shift; done ;;
    -*) echo "submit_sweep.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) break ;;
  esac
done
if [ $# -ne 2 ]; then
  echo "usage: submit_sweep.sh [-n SHARDS] [-c CPUS] [-b SKYHERD] [-- SBATCH_ARGS...] SWEEP.yaml OUT" >&2
  exit 2
fi
case "$shards" in ''|*[!0-9]*|0) echo "submit_sweep.sh: -n wants a count >= 1, got '$shards'" >&2; exit 2 ;; esac
case "$cpus" in ''|*[!0-9]*|0) echo "submit_sweep.sh: -c wants a count >= 1, got '$cpus'" >&2; exit 2 ;; esac
if [ -z "$bin" ]; then
  if [ -x "$here/../../build/skyherd" ]; then bin="$here/../../build/skyherd"; else bin=$(command -v skyherd || true); fi
fi
[ -n "$bin" ] && [ -x "$bin" ] || { echo "submit_sweep.sh: no skyherd executable (give -b PATH)" >&2; exit 2; }
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
sweep=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mkdir -p "$2/logs"
out=$(cd "$2" && pwd)

# The sweep is checked here, before anything is queued (FILE:LINE:COL errors).
if ! "$bin" batch "$sweep" --out "$out" --dry-run; then
  echo "submit_sweep.sh: the sweep has errors; nothing submitted" >&2
  exit 2
fi

# The tasks inherit this environment (sbatch's default --export=ALL). An
# explicit --export=ALL,VAR=... makes slurmd load the user's login
# environment first, which costs seconds per task.
export SKYHERD_BIN="$bin" SKYHERD_JOBS="$cpus"
array=$(sbatch --parsable --job-name=skyherd-shard --array="0-$((shards - 1))" \
  --cpus-per-task="$cpus" --output="$out/logs/shard-%a.out" "${extra[@]}" \
  "$here/skyherd_array.sbatch" "$sweep" "$out")
array=${array%%;*}

dirs=""
for ((i = 0; i < shards; i++)); do dirs+=" $(printf '%q' "$out/shard-$i")"; done
merge=$(sbatch --parsable --job-name=skyherd-merge --dependency="afterok:$array" \
  --kill-on-invalid-dep=yes --output="$out/logs/merge.out" "${extra[@]}" \
  --wrap="exec $(printf '%q' "$bin") merge$dirs --out $(printf '%q' "$out")")
merge=${merge%%;*}

echo "submitted: array job $array ($shards shards of $sweep), merge job $merge after it"
echo "results: $out/results.csv, summary.md (when job $merge is done); logs: $out/logs/"
echo "SKYHERD_ARRAY_JOB=$array"
echo "SKYHERD_MERGE_JOB=$merge"
