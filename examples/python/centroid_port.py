"""The `centroid` baseline (controllers/centroid_navigator.cpp, docs/baselines.md)
as a skyherd Python controller: a numpy port doing the same floating-point
operations in the same order, so its trajectory equals the built-in one bit
for bit (python/tests/test_controllers_cli.py checks it).

    navigator:
      type: python
      python:
        module: centroid_port.py      # relative to the scenario file
        class: CentroidPort
        params: {standoff: 10, hold_distance: 6, tracking_gain: 0.5}

Every step: brake while a sheep is closer than hold_distance ("hold"); else
track the point `standoff` behind the observed sheep's centroid, on the line
from the goal through it ("drive"); with no sheep in sight, brake and hover
("search"). The target velocity gain * (target - p) is tracked with the
capped law a = sat_a((sat_v(v_ref) - v) / tau) of docs/model.md.
"""

import math

import numpy as np


def _saturate(x, y, z, max_hor, max_up, max_down):
    # agents/caps.cpp: the horizontal norm scaled, the vertical clamped.
    hor = math.sqrt(x * x + y * y)
    if hor > max_hor:
        s = max_hor / hor
        x, y = x * s, y * s
    z = -max_down if z < -max_down else (max_up if max_up < z else z)
    return x, y, z


def _unit_or(x, y, z, fallback):
    n = math.sqrt(x * x + y * y + z * z)
    return (x / n, y / n, z / n) if n > 0 else fallback


class CentroidPort:
    def __init__(self, params, info):
        self.standoff = float(params.get("standoff", 10.0))
        self.hold_distance = float(params.get("hold_distance", 6.0))
        self.gain = float(params.get("tracking_gain", 0.5))
        lim = info.navigator_limits
        self.v_caps = (lim.v_max_hor_mps, lim.v_max_up_mps, lim.v_max_down_mps)
        self.a_caps = (lim.a_max_hor_mps2, lim.a_max_up_mps2, lim.a_max_down_mps2)
        self.inv_tau = 1.0 / info.navigator_tau_s
        # Target points stay high enough that the safety sphere clears the floor.
        self.min_altitude = info.altitude_floor_m + info.r_safe_m
        self.mode = "search"

    def act(self, obs):
        px, py, pz = obs.p.tolist()
        vx, vy, vz = obs.v.tolist()
        ref = self._v_ref(obs, px, py, pz)
        sx, sy, sz = _saturate(*ref, *self.v_caps)
        k = self.inv_tau
        return _saturate((sx - vx) * k, (sy - vy) * k, (sz - vz) * k, *self.a_caps)

    def status(self):
        return self.mode

    def _v_ref(self, obs, px, py, pz):
        sheep = obs.sheep_p
        if len(sheep) == 0:
            self.mode = "search"
            return 0.0, 0.0, 0.0
        d = sheep - obs.p
        nearest = math.sqrt(float(np.min(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2])))
        if nearest < self.hold_distance:
            self.mode = "hold"
            return 0.0, 0.0, 0.0
        self.mode = "drive"
        cx, cy, cz = (np.add.reduce(sheep, axis=0) / len(sheep)).tolist()
        gx, gy, gz = obs.goal.tolist()
        # "Behind" the centroid as seen from the goal; at the goal, the
        # navigator's side of it; +x when the navigator is there too.
        ux, uy, uz = _unit_or(cx - gx, cy - gy, cz - gz, _unit_or(px - cx, py - cy, pz - cz, (1.0, 0.0, 0.0)))
        tx, ty, tz = cx + self.standoff * ux, cy + self.standoff * uy, cz + self.standoff * uz
        tz = max(tz, self.min_altitude)
        g = self.gain
        return g * (tx - px), g * (ty - py), g * (tz - pz)
