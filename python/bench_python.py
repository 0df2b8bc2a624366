"""Speed of the Python paths (docs/performance.md, "Python"), on one core:

1. env: HerdingEnv.step with a numpy action at N = 14 (the paper scenario,
   navigator idle: the action is the navigator's command, no DWA), steps/s.
2. navigator.type python against the built-in centroid, per step: the same
   Python loop of Simulation.step() over the paper scenario, with the
   navigator built in (idle, centroid) or in Python (Zero: returns a constant
   tuple, the cost of the bridge itself; CentroidPort: the numpy port).
   The overhead of python is  t(Zero) - t(idle)  (the mechanism) and
   t(CentroidPort) - t(centroid)  (a real controller).
3. The same through `skyherd run` (the CLI's embedded interpreter, the
   trajectory written): wall time per step (summary.json's wall_time_s).

Each figure is the median of REPEATS timings.

    PYTHONPATH=build/python taskset -c 0 /usr/bin/python3 python/bench_python.py
    (SKYHERD_BUILD_DIR: the build tree of the CLI, default build/; BENCH_REPEATS)
"""

import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

# This folder holds the package's sources (python/skyherd, without the
# extension): import the built package of PYTHONPATH instead.
sys.path = [p for p in sys.path if pathlib.Path(p or ".").resolve() != pathlib.Path(__file__).resolve().parent]
import skyherd  # noqa: E402
from skyherd.env import HerdingEnv  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
BUILD = pathlib.Path(os.environ.get("SKYHERD_BUILD_DIR", REPO / "build"))
PAPER = REPO / "scenarios" / "paper_dispersed.yaml"
PORT = REPO / "examples" / "python" / "centroid_port.py"
ZERO = REPO / "python" / "tests" / "controllers" / "behaviours.py"
REPEATS = int(os.environ.get("BENCH_REPEATS", "5"))
# Long runs that never end early: the goal is not a stop.
LONG = {"duration": 3600.0, "goal.stop_when_all_in": False}  # 60,000 steps


def median_time(f):
    times = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def bench_env(steps=50_000):
    env = HerdingEnv(PAPER, overrides={"navigator.type": "idle", **LONG})
    rng = np.random.default_rng(1)
    actions = rng.uniform(-1, 1, size=(1024, 3))

    def loop():
        env.reset(seed=1)
        for k in range(steps):
            env.step(actions[k & 1023])

    t = median_time(loop)
    return steps / t


def python_sets(module, cls):
    return {"navigator.type": "python", "navigator.python.module": str(module), "navigator.python.class": cls}


def per_step_us(overrides, steps=5_000):
    sim = skyherd.Simulation(skyherd.load_scenario(PAPER, {**LONG, **overrides}))

    def loop():
        sim.reset()
        for _ in range(steps):
            sim.step()

    return median_time(loop) / steps * 1e6


def cli_wall_s(sets, duration):
    """Median wall time of `skyherd run` (the process, start to exit)."""
    exe = BUILD / "skyherd"
    walls = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(REPEATS):
            out = pathlib.Path(tmp) / f"r{k}"
            args = [str(exe), "run", str(PAPER), "--out", str(out), "-q", "--set", f"duration={duration}",
                    "--set", "goal.stop_when_all_in=false"]
            for s in sets:
                args += ["--set", s]
            t0 = time.perf_counter()
            subprocess.run(args, check=True, capture_output=True)
            walls.append(time.perf_counter() - t0)
    return statistics.median(walls)


def cli_per_step_us(sets, short=60.0, long=600.0):
    """Per step: the difference of a long and a short run over their
    difference in steps (so the start, the interpreter's and numpy's
    imports among it, cancels); and that start-up itself [s]."""
    a, b = cli_wall_s(sets, short), cli_wall_s(sets, long)
    steps = round((long - short) / 0.06)
    per_step = (b - a) / steps
    return per_step * 1e6, a - per_step * round(short / 0.06)


def main():
    print(f"python {sys.version.split()[0]}, numpy {np.__version__}, repeats {REPEATS} (medians)")
    print(f"1. HerdingEnv.step, numpy action, N = 14, no DWA: {bench_env():,.0f} steps/s")
    idle = per_step_us({"navigator.type": "idle"})
    zero = per_step_us(python_sets(ZERO, "Zero"))
    centroid = per_step_us({"navigator.type": "centroid"})
    port = per_step_us(python_sets(PORT, "CentroidPort"))
    print("2. Simulation.step() from Python, per step [us]:")
    print(f"   idle {idle:.2f}, python Zero {zero:.2f}: the python navigator's own overhead {zero - idle:.2f} us")
    print(f"   centroid {centroid:.2f}, python CentroidPort {port:.2f}: +{port - centroid:.2f} us")
    c_idle = cli_per_step_us(["navigator.type=idle"])
    c_centroid = cli_per_step_us(["navigator.type=centroid"])
    c_zero = cli_per_step_us([f"navigator.type=python", f"navigator.python.module={ZERO}",
                              "navigator.python.class=Zero"])
    c_port = cli_per_step_us([f"navigator.type=python", f"navigator.python.module={PORT}",
                              "navigator.python.class=CentroidPort"])
    print("3. skyherd run (embedded Python, every output written), wall time per step [us] (start-up [s]):")
    print(f"   idle {c_idle[0]:.2f} ({c_idle[1]:.3f}), python Zero {c_zero[0]:.2f} ({c_zero[1]:.3f}): "
          f"+{c_zero[0] - c_idle[0]:.2f} us")
    print(f"   centroid {c_centroid[0]:.2f} ({c_centroid[1]:.3f}), python CentroidPort {c_port[0]:.2f} "
          f"({c_port[1]:.3f}): +{c_port[0] - c_centroid[0]:.2f} us")


if __name__ == "__main__":
    main()
