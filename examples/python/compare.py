"""Summarises a batch of compare_sweep.yaml: per navigator, the runs that
delivered every sheep and the mean completion time; and whether the port
(python) and the built-in centroid agree run for run.

    skyherd batch examples/python/compare_sweep.yaml --out runs/compare -j 2
    python3 examples/python/compare.py runs/compare
"""

import csv
import statistics
import sys
from collections import defaultdict


def main(batch_dir):
    with open(f"{batch_dir}/results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    by_type = defaultdict(list)
    for row in rows:
        by_type[row["navigator.type"]].append(row)
    print(f"{'navigator':<10} {'runs':>4} {'success':>7} {'mean completion [s]':>20}")
    for name, runs in sorted(by_type.items()):
        ok = [r for r in runs if r["status"] == "ok" and r["success"] == "true"]
        times = [float(r["completion_time_s"]) for r in ok]
        mean = f"{statistics.mean(times):.2f}" if times else "-"
        print(f"{name:<10} {len(runs):>4} {len(ok):>7} {mean:>20}")
    # Same layouts (common_seeds): the port's results equal centroid's.
    key = ("seed", "success", "completion_time_s", "sheep_in_goal")
    port = sorted(tuple(r.get(k) for k in key) for r in by_type.get("python", []))
    builtin = sorted(tuple(r.get(k) for k in key) for r in by_type.get("centroid", []))
    print("port == centroid run for run:", port == builtin)
    return 0 if port == builtin else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "runs/compare"))
