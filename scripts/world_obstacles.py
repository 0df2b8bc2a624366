#!/usr/bin/env python3
"""Prints the proposed `obstacles:` lists of scenarios/forest.yaml and
scenarios/urban.yaml (docs/world.md, "Shipped obstacle layouts") as YAML.

    python3 scripts/world_obstacles.py forest
    python3 scripts/world_obstacles.py urban

Deterministic: Python's random.Random(seed).random() is the same sequence on
every Python 3 version. Only the standard library is used.
"""
import random
import sys

# The paper's layout (scenarios/paper_dispersed.yaml): clusters at y >= -22.5
# (the southern one at (5, -20, 25), spread 2.5), goal (0, -100, 40) of radius
# 10, flight band z 25..40 m.


def forest(seed=14):
    """About 30 tall trees (cylinders) between the flock and the goal: a
    rejection-sampled scatter over x in [-35, 35], y in [-82, -30], trunks at
    least 8 m apart (centre to centre), 10 m clear of the goal region and of
    the southern cluster, 45-60 m tall so that they stand across the whole
    flight band."""
    rng = random.Random(seed)
    trees = []
    tries = 0
    while len(trees) < 30 and tries < 100000:
        tries += 1
        x = round(-35 + 70 * rng.random(), 1)
        y = round(-82 + 52 * rng.random(), 1)
        r = round(0.4 + 0.8 * rng.random(), 2)
        h = round(45 + 15 * rng.random(), 1)
        if any((x - tx) ** 2 + (y - ty) ** 2 < 8.0 ** 2 for tx, ty, _, _ in trees):
            continue
        if x * x + (y + 100) ** 2 < 20.0 ** 2:  # goal radius 10 + 10 m
            continue
        trees.append((x, y, r, h))
    lines = ["obstacles:   # %d trees (scripts/world_obstacles.py forest)" % len(trees)]
    for k, (x, y, r, h) in enumerate(trees, 1):
        lines.append("  - {name: tree%02d, type: cylinder, base: [%g, %g, 0], radius: %g, height: %g}"
                     % (k, x, y, r, h))
    return lines


def urban():
    """A street canyon from the flock towards the goal: 16 m wide (|x| < 8),
    y from -27 to -83, three buildings (boxes, 50-70 m tall) on each side with
    4 m alleys between them, two street poles and a tethered balloon in the
    flight band, and one building turned by 20 deg at the west exit."""
    lines = ["obstacles:   # street canyon (scripts/world_obstacles.py urban)"]
    heights = {("w", 1): 60, ("w", 2): 50, ("w", 3): 70, ("e", 1): 55, ("e", 2): 65, ("e", 3): 50}
    for side, sx in (("w", -1), ("e", 1)):
        for b, yc in ((1, -35), (2, -55), (3, -75)):
            hz = heights[(side, b)] / 2
            lines.append("  - {name: block_%s%d, type: box, center: [%g, %g, %g], half_extents: [10, 8, %g], yaw: 0}"
                         % (side, b, sx * 18, yc, hz, hz))
    lines.append("  - {name: block_w4, type: box, center: [-24, -92, 30], half_extents: [8, 5, 30], yaw: 20}")
    lines.append("  - {name: pole_w, type: cylinder, base: [-6, -45, 0], radius: 0.3, height: 42}")
    lines.append("  - {name: pole_e, type: cylinder, base: [6, -65, 0], radius: 0.3, height: 42}")
    lines.append("  - {name: balloon, type: sphere, center: [0, -55, 34], radius: 2}")
    return lines


if __name__ == "__main__":
    which = sys.argv[1] if len(sys.argv) > 1 else ""
    if which not in ("forest", "urban"):
        sys.exit("usage: world_obstacles.py forest|urban")
    print("\n".join(forest() if which == "forest" else urban()))
