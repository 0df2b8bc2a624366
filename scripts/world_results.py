#!/usr/bin/env python3
"""world_results.py BATCH_DIR AXIS: docs/results.md's wind and noise tables from a batch directory.

Reads BATCH_DIR/results.csv (one row per run, skyherd batch) and prints one Markdown table row per
(AXIS value, navigator): runs, successes, the success rate with its exact (Clopper-Pearson) 95 %
interval, the median [q1, q3] completion time of the successful runs, the mean number of sheep in the goal at the
end, the mean contact events (of which with the ground) and the mean loss-of-separation events of the audit's built-in profile (summary.json's
profile_events_loss_of_separation) per run. Standard library only.

    python3 scripts/world_results.py runs/wind wind.mean
    python3 scripts/world_results.py --self-test
"""
import csv
import math
import os
import re
import sys


def binom_cdf(k, n, p):
    """P(X <= k) for X ~ Binomial(n, p), summed exactly term by term."""
    return sum(math.comb(n, i) * p**i * (1 - p) ** (n - i) for i in range(0, k + 1))


def clopper_pearson(k, n, alpha=0.05):
    """Exact two-sided interval: lo solves P(X >= k | lo) = alpha/2, hi solves P(X <= k | hi) = alpha/2."""
    if n <= 0:
        return (math.nan, math.nan)

    def solve(f):  # f increasing in p on [0, 1]; the root by bisection
        a, b = 0.0, 1.0
        for _ in range(200):
            m = (a + b) / 2
            if f(m) < 0:
                a = m
            else:
                b = m
        return (a + b) / 2

    lo = 0.0 if k == 0 else solve(lambda p: (1 - binom_cdf(k - 1, n, p)) - alpha / 2)
    hi = 1.0 if k == n else solve(lambda p: alpha / 2 - binom_cdf(k, n, p))
    return (lo, hi)


def quantile(sorted_xs, q):
    """Linear interpolation between order statistics (R type 7, as skyherd batch)."""
    if not sorted_xs:
        return math.nan
    h = (len(sorted_xs) - 1) * q
    lo = math.floor(h)
    if lo + 1 >= len(sorted_xs):
        return sorted_xs[-1]
    return sorted_xs[lo] + (h - lo) * (sorted_xs[lo + 1] - sorted_xs[lo])


def self_test():
    # Closed forms at the ends: 0/n has hi = 1 - (alpha/2)^(1/n), n/n has lo = (alpha/2)^(1/n).
    lo, hi = clopper_pearson(0, 10)
    assert lo == 0.0 and abs(hi - (1 - 0.025 ** 0.1)) < 1e-12, (lo, hi)
    lo, hi = clopper_pearson(10, 10)
    assert hi == 1.0 and abs(lo - 0.025 ** 0.1) < 1e-12, (lo, hi)
    # 8/10: R's binom.test(8, 10) gives 0.4439045 0.9747893.
    lo, hi = clopper_pearson(8, 10)
    assert abs(lo - 0.4439045) < 1e-7 and abs(hi - 0.9747893) < 1e-7, (lo, hi)
    # 5/10 is symmetric about 1/2: 0.1870860 0.8129140.
    lo, hi = clopper_pearson(5, 10)
    assert abs(lo - 0.1870860) < 1e-7 and abs(lo + hi - 1) < 1e-12, (lo, hi)
    print("self-test: ok")


def label(value):
    """A sensing section as its noise levels ("navigator 0.5 m, sheep 0.5 m"); other values as given."""
    found = re.findall(r"(navigator|sheep): \{position_noise: ([0-9.e+-]+)\}", value)
    return ", ".join(f"{who} {x} m" for who, x in found) if found else value


def number(row, key):
    v = row.get(key, "")
    try:
        return float(v)
    except ValueError:
        return None


def main(argv):
    if argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    batch, axis = argv[1], argv[2]
    path = os.path.join(batch, "results.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or axis not in rows[0]:
        print(f"{path}: no column {axis!r}", file=sys.stderr)
        return 2
    cells = {}
    for r in rows:
        cells.setdefault((r[axis], r["navigator.type"]), []).append(r)
    print(f"| {axis} | navigator | runs | success | rate [95 % CI, exact] | completion [s]: median [q1, q3] "
          "| in goal at end / run | contacts / run (ground) | loss of separation / run |")
    print("|---|---|---:|---:|---|---|---:|---:|---:|")
    for (value, nav), rs in cells.items():
        done = [r for r in rs if r.get("success") in ("true", "false")]
        k = sum(1 for r in done if r["success"] == "true")
        n = len(done)
        lo, hi = clopper_pearson(k, n)
        times = sorted(t for t in (number(r, "completion_time_s") for r in done if r["success"] == "true") if t is not None)
        t = "-" if not times else f"{quantile(times, 0.5):.1f} [{quantile(times, 0.25):.1f}, {quantile(times, 0.75):.1f}]"
        contacts = [number(r, "contact_events") for r in done]
        ground = [number(r, "ground_contact_events") for r in done]
        in_goal = [number(r, "sheep_in_goal") for r in done]
        los = [number(r, "profile_events_loss_of_separation") for r in done]
        mean = lambda xs: sum(xs) / len(xs) if xs and None not in xs else math.nan
        failed = len(rs) - n
        runs = f"{len(rs)}" + (f" ({failed} failed)" if failed else "")
        print(f"| {label(value)} | {nav} | {runs} | {k}/{n} | {k / n if n else math.nan:.2f} [{lo:.2f}, {hi:.2f}] | {t} "
              f"| {mean(in_goal):.1f} | {mean(contacts):.1f} ({mean(ground):.1f}) | {mean(los):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
