"""A Gymnasium-style environment of the herding task (docs/python.md, "The environment").

    from skyherd.env import HerdingEnv
    env = HerdingEnv("scenarios/paper_dispersed.yaml", render_mode="rgb_array")
    obs, info = env.reset(seed=7)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

It follows Gymnasium's Env API exactly; it subclasses gymnasium.Env and uses
gymnasium.spaces.Box when Gymnasium is importable, and stand-ins of the same
API otherwise (skyherd._spaces).

Action: the navigator's acceleration normalised to its caps, a (3,) array in
[-1, 1]: a = (u_x a_max_hor, u_y a_max_hor, u_z a_max_up (u_z >= 0) or
u_z a_max_down (u_z < 0)). It goes through the tick's cap stage like every
navigator command: a horizontal part beyond the cap, a value outside [-1, 1]
or a command that would break the velocity caps is saturated and counted
(summary()["navigator_saturations"]).

Observation: a float64 array of 6 + 7 N numbers (N = sheep.count), positions
relative to the goal's centre:

    [0:3]            navigator position - goal [m]
    [3:6]            navigator velocity [m/s]
    [6 + 7i]         sheep i's mask: 1 when the navigator senses it (within its
                     sensing radius, not delivered), else 0
    [7 + 7i : 10 + 7i]   sheep i's position - goal [m]  (0 when masked)
    [10 + 7i : 13 + 7i]  sheep i's velocity [m/s]       (0 when masked)

Reward (Reward below, configurable): progress * (D before - D after) -
contact * (contacts begun in the step) - step + success (when terminated), D
the sheep's mean distance to the goal's centre [m].

terminated: every sheep is in the goal. truncated: the scenario's duration
is reached (and not terminated).
"""

from dataclasses import dataclass

import numpy as np

from . import _core, _scenario

try:  # Gymnasium when it is there; otherwise the same API (skyherd._spaces)
    import gymnasium as _gym

    _Env = _gym.Env
    Box = _gym.spaces.Box
except ImportError:  # pragma: no cover - Gymnasium is not in Debian 12
    from ._spaces import Box, Env as _Env


@dataclass
class Reward:
    """The reward's weights: each step gives
    progress * (decrease of the sheep's mean distance to the goal, m)
    - contact * (contacts begun: sheep-sheep, navigator-sheep, ground)
    - step
    + success when every sheep is in the goal (terminated)."""

    progress: float = 1.0
    contact: float = 1.0
    success: float = 100.0
    step: float = 0.0


class HerdingEnv(_Env):
    """The scenario's world, its navigator driven by the agent's action."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, scenario, overrides=None, reward=None, render_mode=None, render_size=(640, 480)):
        """scenario: a skyherd.Scenario, a path or YAML text (overrides as in
        skyherd.load_scenario). reward: a Reward or a dict of its fields.
        render_mode: None or "rgb_array" (render() returns an (H, W, 3) uint8
        array drawn by skyherd's OSMesa renderer); render_size: (W, H), even."""
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: one of {self.metadata['render_modes']} or None")
        self.scenario = _scenario(scenario, overrides)
        self.reward_weights = reward if isinstance(reward, Reward) else Reward(**(reward or {}))
        self.render_mode = render_mode
        self.sim = _core.Simulation(self.scenario)
        self._core = _core._EnvCore(self.sim)
        n = self.scenario.n_sheep
        low = np.full(self._core.obs_size, -np.inf)
        high = np.full(self._core.obs_size, np.inf)
        low[6::7], high[6::7] = 0.0, 1.0  # the masks
        self.observation_space = Box(low, high, dtype=np.float64)
        self.action_space = Box(-1.0, 1.0, shape=(3,), dtype=np.float32)
        self.n_sheep = n
        w, h = render_size  # checked as render.width and render.height are (ScenarioError)
        self._render_scenario = (_scenario(self.scenario, {"render.width": int(w), "render.height": int(h)})
                                 if render_mode == "rgb_array" else None)
        self._renderer = None
        self._distance_m = 0.0
        self._ended = True

    def reset(self, *, seed=None, options=None):
        """Starts an episode: with seed, the scenario run with that seed (as
        `skyherd run --seed SEED`) and the environment's np_random seeded with
        it; without, a seed drawn from np_random. Returns (obs, info)."""
        super().reset(seed=seed)
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(0, 2**63))
        obs, self._distance_m = self._core.reset(episode_seed)
        self._ended = False
        if self._renderer is not None:
            self._renderer.reset()
        info = {"seed": episode_seed, "sheep_in_goal": self.sim.sheep_in_goal, "flock_distance_m": self._distance_m}
        return obs, info

    def step(self, action):
        """One tick with the action as the navigator's (normalised)
        acceleration. Returns (obs, reward, terminated, truncated, info)."""
        if self._ended:
            raise RuntimeError("HerdingEnv.step: the episode has ended (or not started): call reset()")
        obs, terminated, truncated, distance_m, begun, in_goal = self._core.step(action)
        w = self.reward_weights
        reward = w.progress * (self._distance_m - distance_m) - w.contact * begun - w.step
        if terminated:
            reward += w.success
        self._distance_m = distance_m
        self._ended = terminated or truncated
        info = {"sheep_in_goal": in_goal, "flock_distance_m": distance_m, "contacts_begun": begun}
        return obs, float(reward), terminated, truncated, info

    def render(self):
        """rgb_array mode: the current state as an (H, W, 3) uint8 array;
        None without a render mode (Gymnasium's rule)."""
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = _core._FrameRenderer(self._render_scenario)
        return self._renderer.render(self.sim)

    def close(self):
        self._renderer = None
