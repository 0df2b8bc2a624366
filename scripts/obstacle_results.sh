#!/usr/bin/env bash
# docs/results.md's obstacle table (issue 14): the paper's navigator and the four baselines on
# scenarios/forest.yaml and scenarios/urban.yaml, seeds 1..20 each (sweeps/forest.yaml,
# sweeps/urban.yaml), one run at a time; prints the table from the batches' results.csv.
# Usage: scripts/obstacle_results.sh [OUT_DIR]   (batches go to OUT_DIR/forest and OUT_DIR/urban,
# default runs/obstacles; an existing batch of the same sweep is resumed, not rerun)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/obstacles}
bin=${SKYHERD:-build/skyherd}
for w in forest urban; do
  "$bin" batch "sweeps/$w.yaml" --out "$out/$w" -j "${JOBS:-1}" >/dev/null
done
python3 - "$out" <<'PY'
import csv, math, statistics, sys
out = sys.argv[1]
z = 1.959963984540054
def wilson(k, n):  # the batch reports' interval (docs/batch.md)
    c = (k + z * z / 2) / (n + z * z)
    h = z / (n + z * z) * math.sqrt(k * (n - k) / n + z * z / 4)
    return max(0.0, c - h), min(1.0, c + h)
print("| scenario | navigator | success | 95 % interval (Wilson) | completion median [s] (IQR) | "
      "contact events | obstacle contact events | min obstacle distance [m] | infeasible replans |")
print("|---|---|---:|---|---:|---:|---:|---:|---:|")
for w in ("forest", "urban"):
    rows = list(csv.DictReader(open(f"{out}/{w}/results.csv")))
    for nav in ("dwa", "strombom", "centroid", "farthest", "outmost"):
        r = [x for x in rows if x["controller"] == nav]
        n = len(r)
        k = sum(x["success"] == "true" for x in r)
        lo, hi = wilson(k, n)
        t = sorted(float(x["completion_time_s"]) for x in r if x["completion_time_s"])
        if t:
            q = statistics.quantiles(t, n=4, method="inclusive") if len(t) > 1 else [t[0]] * 3
            times = f"{q[1]:.1f} ({q[0]:.1f}-{q[2]:.1f})"
        else:
            times = "-"
        contacts = sum(int(x["contact_events"]) for x in r)
        obstacle = sum(int(x["obstacle_contact_events"]) for x in r)
        dmin = min(float(x["min_obstacle_distance_m"]) for x in r)
        infeasible = sum(int(x["navigator_infeasible_replans"]) for x in r)
        print(f"| {w} | {nav} | {k}/{n} | [{lo:.2f}, {hi:.2f}] | {times} | {contacts} | {obstacle} | "
              f"{dmin:.2f} | {infeasible} |")
PY
