#!/usr/bin/env bash
# Writes the tables of docs/results.md: the paper scenario, and 20 seeds of
# scenarios/random_dispersed.yaml, for the dwa and strombom navigators.
# Usage: scripts/results.sh [OUT_DIR]   (runs go to OUT_DIR, default runs/results)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/results}
bin=${SKYHERD:-build/skyherd}
mkdir -p "$out"
for nav in dwa strombom; do
  "$bin" run scenarios/paper_dispersed.yaml --out "$out/paper-$nav" --overwrite -q \
    --set navigator.type=$nav >/dev/null
  for seed in $(seq 1 20); do
    "$bin" run scenarios/random_dispersed.yaml --out "$out/random-$nav-$seed" --overwrite -q \
      --seed "$seed" --set navigator.type=$nav >/dev/null
  done
done
python3 - "$out" <<'PY'
import json, sys, statistics
out = sys.argv[1]
def load(name):
    return json.load(open(f"{out}/{name}/summary.json"))
def row(label, j):
    t = j["completion_time_s"]
    return (f"| {label} | {'yes' if j['success'] else 'no'} | {t:.2f} |" if t is not None else
            f"| {label} | no | - |") + (f" {j['sheep_in_goal']}/{j['n_sheep']} | {j['contact_events']} |"
            f" {j['cap_violations']} | {j['min_sheep_sheep_distance_m']:.2f} | {j['min_navigator_sheep_distance_m']:.2f} |")
print("### Paper scenario (scenarios/paper_dispersed.yaml)\n")
print("| navigator | success | completion [s] | in goal | contacts | cap violations | min sheep-sheep [m] | min navigator-sheep [m] |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for nav in ("dwa", "strombom"):
    print(row(nav, load(f"paper-{nav}")))
print("\n### 20 random layouts (scenarios/random_dispersed.yaml, seeds 1-20)\n")
print("| seed | dwa: success | dwa: time [s] | dwa: contacts | strombom: success | strombom: time [s] | strombom: in goal | strombom: contacts |")
print("|---:|---|---:|---:|---|---:|---:|---:|")
agg = {"dwa": [], "strombom": []}
for seed in range(1, 21):
    cells = [str(seed)]
    for nav in ("dwa", "strombom"):
        j = load(f"random-{nav}-{seed}")
        agg[nav].append(j)
        t = j["completion_time_s"]
        cells += ["yes" if j["success"] else "no", f"{t:.2f}" if t is not None else "-"]
        if nav == "strombom":
            cells.append(f"{j['sheep_in_goal']}/{j['n_sheep']}")
        cells.append(str(j["contact_events"]))
    print("| " + " | ".join(cells) + " |")
print()
for nav, js in agg.items():
    ok = [j for j in js if j["success"]]
    times = [j["completion_time_s"] for j in ok]
    med = f"{statistics.median(times):.1f} s" if times else "-"
    print(f"- {nav}: {len(ok)}/20 succeed, median completion {med}, "
          f"{sum(j['contact_events'] for j in js)} contact events, {sum(j['cap_violations'] for j in js)} cap violations")
PY
