"""skyherd.Simulation against the CLI and against hand computations."""

import filecmp
import json

import numpy as np
import pytest

import skyherd
from conftest import PAPER, REPO, one_sheep_text, run_cli, set_args

RANDOM = REPO / "scenarios" / "random_dispersed.yaml"

SHORT = {"duration": 6.0}  # 100 steps of the paper scenario


def cli_run(exe, tmp_path, name, sets, seed=None, scenario=PAPER):
    out = tmp_path / name
    args = ["run", scenario, "--out", out, "-q", *set_args(sets)]
    if seed is not None:
        args += ["--seed", seed]
    r = run_cli(exe, *args)
    assert r.returncode == 0, r.stderr
    return out


@pytest.mark.parametrize("navigator", ["dwa", "centroid", "strombom"])
def test_step_none_trajectory_is_byte_identical_to_skyherd_run(skyherd_bin, tmp_path, navigator):
    sets = [f"duration={SHORT['duration']}", f"navigator.type={navigator}"]
    cli = cli_run(skyherd_bin, tmp_path, "cli", sets, seed=3)
    sim = skyherd.Simulation(skyherd.load_scenario(PAPER, sets + ["seed=3"]))
    traj, events = tmp_path / "py_trajectory.csv", tmp_path / "py_events.csv"
    sim.add_recorder(skyherd.TrajectoryRecorder(str(traj)))
    sim.add_recorder(skyherd.EventsRecorder(str(events)))
    steps = 0
    while sim.step(None):
        steps += 1
    sim.finish()
    assert steps == 100  # 6 s / 0.06 s: records 0..100, the last one does not step
    assert (cli / "trajectory.csv").read_bytes() == traj.read_bytes()
    assert (cli / "events.csv").read_bytes() == events.read_bytes()


def test_reset_with_a_seed_is_the_cli_seed(skyherd_bin, tmp_path):
    sets = ["duration=1.2", "navigator.type=centroid"]  # a layout drawn from the seed
    cli = cli_run(skyherd_bin, tmp_path, "cli", sets, seed=11, scenario=RANDOM)
    sim = skyherd.Simulation(skyherd.load_scenario(RANDOM, sets))
    traj = tmp_path / "py.csv"
    sim.add_recorder(skyherd.TrajectoryRecorder(str(traj)))
    sim.reset(seed=11)
    while sim.step():
        pass
    sim.finish()
    assert (cli / "trajectory.csv").read_bytes() == traj.read_bytes()


def test_skyherd_run_writes_the_cli_run_directory(skyherd_bin, tmp_path):
    sets = ["duration=3", "navigator.type=dwa"]
    cli = cli_run(skyherd_bin, tmp_path, "cli", sets)
    summary = skyherd.run(PAPER, tmp_path / "py", overrides=sets)
    py = tmp_path / "py"
    names = sorted(p.name for p in cli.iterdir())
    assert names == sorted(p.name for p in py.iterdir())
    for name in names:
        if name in ("summary.json", ".skyherd"):
            continue
        assert filecmp.cmp(cli / name, py / name, shallow=False), name
    a, b = json.loads((cli / "summary.json").read_text()), json.loads((py / "summary.json").read_text())
    a.pop("wall_time_s"), b.pop("wall_time_s"), summary.pop("wall_time_s")
    assert a == b == summary


def test_external_acceleration_is_applied_exactly_within_the_caps():
    sc = skyherd.load_scenario(PAPER, {"duration": 1.2, "navigator.type": "idle"})
    sim = skyherd.Simulation(sc)
    p0, v0 = sim.positions[-1].copy(), sim.velocities[-1].copy()
    a = np.array([1.0, -0.5, 0.25])  # within a_max_hor = 3, a_max_up = 2; v + a dt far within the speed caps
    sim.step(a)
    dt = 0.06
    # explicit Euler (docs/model.md): p += v dt, then v += a dt
    np.testing.assert_array_equal(sim.positions[-1], p0 + v0 * dt)
    np.testing.assert_array_equal(sim.velocities[-1], v0 + a * dt)
    assert sim.summary()["navigator_saturations"] == 0


def test_external_acceleration_beyond_the_caps_is_saturated_and_counted():
    sc = skyherd.load_scenario(PAPER, {"duration": 1.2, "navigator.type": "idle"})
    sim = skyherd.Simulation(sc)
    sim.step([30.0, 40.0, -9.0])  # |a_hor| = 50 > 3, a_z < -2
    sim.step([0.1, 0.0, 0.0])      # within the caps
    sim.step((0.0, 0.0, 100.0))
    dt = 0.06
    v = sim.velocities[-1]
    # first step: a_hor scaled to 3 along (0.6, 0.8), a_z clamped to -2; third: a_z clamped to 2
    np.testing.assert_allclose(v, [3 * 0.6 * dt + 0.1 * dt, 3 * 0.8 * dt, -2 * dt + 2 * dt], atol=1e-15)
    assert sim.summary()["navigator_saturations"] == 2
    with pytest.raises(ValueError):
        sim.step([1.0, 2.0])  # not 3 numbers


def test_state_views_are_read_only_and_follow_the_state():
    sc = skyherd.load_scenario(PAPER, {"duration": 1.2, "navigator.type": "centroid"})
    sim = skyherd.Simulation(sc)
    p = sim.positions
    assert p.shape == (sc.n_sheep + 1, 3) and sim.velocities.shape == (sc.n_sheep + 1, 3)
    with pytest.raises(ValueError):
        p[0, 0] = 1.0
    start = p.copy()
    # the navigator is last, at navigator.start [0, 30, 35] of the paper file
    np.testing.assert_array_equal(p[-1], [0.0, 30.0, 35.0])
    for _ in range(3):  # everything starts at rest: positions move from the second step on
        sim.step()
    assert sim.positions is p and not np.array_equal(p, start)
    np.testing.assert_array_equal(p[-1], sim.observe().p)
    sim.reset()
    np.testing.assert_array_equal(p, start)


def test_observe_is_what_the_navigator_senses():
    sc = skyherd.load_scenario(PAPER, {"duration": 1.2, "navigator.type": "idle", "navigator.sensing_radius": 30.0})
    sim = skyherd.Simulation(sc)
    obs = sim.observe()
    pos, vel = sim.positions, sim.velocities
    nav = pos[-1]
    # an independent count: sheep within R_d = 30 of the navigator
    within = np.nonzero(np.linalg.norm(pos[:-1] - nav, axis=1) <= 30.0)[0]
    assert 0 < len(within) < sc.n_sheep
    np.testing.assert_array_equal(obs.sheep_ids, within)
    np.testing.assert_array_equal(obs.sheep_p, pos[within])
    np.testing.assert_array_equal(obs.sheep_v, vel[within])
    np.testing.assert_array_equal(obs.goal, [0.0, -100.0, 40.0])
    assert obs.goal_radius == 10.0 and obs.step == 0 and obs.t == 0.0
    sim.step()
    assert sim.observe().step == 1 and sim.observe().t == 0.06


def test_done_summary_and_step_after_the_end():
    sc = skyherd.load_scenario(PAPER, {"duration": 0.3, "navigator.type": "idle"})
    sim = skyherd.Simulation(sc)
    results = []
    while not sim.done:
        results.append(sim.step())
    assert results == [True] * 5 + [False]  # states 0..5, the last one recorded without a step
    s = sim.summary()
    assert s["steps"] == 5 and s["success"] is False and s["navigator_saturations"] == 0
    with pytest.raises(RuntimeError):
        sim.step()
    sim.reset()
    assert not sim.done and sim.step_index == 0


def test_contacts_of_the_step():
    # one resting sheep (every weight of its model 0) and the navigator 1.5 m
    # from it, pushed towards it: their contact is one pair, as deep as the
    # positions say (2 r_indiv - distance)
    sc = skyherd.load_scenario(one_sheep_text(), {
        "sheep.count": 1,
        "sheep.model": "{w_coh: 0, w_sep: 0, w_ali: 0, w_esc: 0}",
        "navigator.start": [1.5, 0, 30], "navigator.type": "idle", "duration": 6})
    sim = skyherd.Simulation(sc)
    assert sim.contacts.shape == (0, 2)
    while len(sim.contacts) == 0:
        sim.step([-1.0, 0.0, 0.0])
    np.testing.assert_array_equal(sim.contacts, [[0, 1]])
    distance = np.linalg.norm(sim.positions[1] - sim.positions[0])
    assert distance < 0.5
    np.testing.assert_allclose(sim.contact_depths, [0.5 - distance], atol=1e-12)
