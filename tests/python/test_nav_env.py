"""volohm.NavEnv and VecNavEnv: the subgoal navigation environment."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import volohm

LAKE = "builtin:frozenlake4x4"  # its change: a pillar at (2, 1), state 9


def test_passes_gymnasiums_env_checker():
    for env in (volohm.NavEnv(LAKE), volohm.NavEnv("builtin:warehouse", notify="flag")):
        assert isinstance(env, gymnasium.Env)
        check_env(env, skip_render_check=True)


def test_drives_the_lake_to_its_goal_and_renders_the_belief():
    env = volohm.NavEnv(LAKE, render_mode="rgb_array")
    assert env.reset(seed=0) == (0, {"events_applied": False})
    for action in [1, 1, 2, 1, 2]:
        obs, reward, terminated, _, info = env.step(action)
        assert (reward, terminated, info["outcome"]) == (0.0, False, "reached")
    assert env.step(2)[:3] == (15, 1.0, True)
    image = env.render()
    assert image.shape == (64, 64, 3) and image.dtype == np.uint8
    assert tuple(image[8, 8]) == (0, 160, 0)  # the start cell
    assert tuple(image[56, 56]) == (31, 119, 180)  # the robot, at the goal


def test_the_map_reports_the_change_at_the_notify_level():
    reports = {}
    for notify in ("cells", "flag", "none"):
        env = volohm.NavEnv(LAKE, notify=notify, events_at_episode=2)
        env.reset(seed=0)
        for action in [1, 1, 2, 1, 2, 2]:  # the first episode: the old route
            env.step(action)
        assert env.reset()[1]["events_applied"]
        seen, changes = [], []
        for action in [1, 1, 0, 3, 1, 3, 1, 3, 1]:  # back and forth below (2, 1)
            info = env.step(action)[4]
            changes += info["belief_changes"]
            if "om_event" in info:
                seen.append(info["om_event"])
        assert (2, 1, "blocked") in changes
        reports[notify] = seen
    assert reports["cells"] and any((2, 1, "blocked") in e for e in reports["cells"][0])
    assert reports["flag"] == [True] * len(reports["cells"])
    assert reports["none"] == []


def test_a_subgoal_into_the_new_pillar_is_refused_once_the_belief_holds_it():
    env = volohm.NavEnv(LAKE)
    assert env.reset(options={"apply_events": True})[1]["events_applied"]  # first call
    env.reset(seed=0, options={"apply_events": True})
    env.step(1)
    env.step(1)  # at (2, 0): the pillar is in view
    obs, reward, terminated, _, info = env.step(2)
    assert (obs, info["outcome"], terminated) == (8, "known_blocked", False)


def test_the_seed_decides_the_sensor_noise():
    """geb079's lidar is noisy (2 cm): the seed decides what the belief sees."""

    def run(seed):
        env = volohm.NavEnv("builtin:geb079")
        out = [env.reset(seed=seed)[0]]
        for action in [2, 2, 1, 3]:
            obs, _, _, _, info = env.step(action)
            out.append((obs, info["outcome"], len(info["belief_changes"])))
        return out

    assert run(4) == run(4)
    assert run(4) != run(5)


def test_the_vector_env_steps_as_its_environments_do_alone():
    n, rng = 4, np.random.default_rng(2)
    actions = rng.integers(4, size=(40, n))
    vec = volohm.VecNavEnv(n, LAKE, threads=2)
    assert isinstance(vec, gymnasium.vector.VectorEnv)
    obs, _ = vec.reset(seed=7)
    # Robot i's world is seeded from 7 + i: one-robot vectors seeded so.
    single = [volohm.VecNavEnv(1, LAKE) for _ in range(n)]
    firsts = [s.reset(seed=7 + i)[0][0] for i, s in enumerate(single)]
    np.testing.assert_array_equal(obs, firsts)
    for row in actions:
        together = vec.step(row)
        apart = [s.step(np.array([a])) for s, a in zip(single, row)]
        for k in range(4):
            np.testing.assert_array_equal(together[k], [a[k][0] for a in apart])
        assert list(together[4]["outcome"]) == [a[4]["outcome"][0] for a in apart]
    one_thread = volohm.VecNavEnv(n, LAKE, threads=1)
    one_thread.reset(seed=7)
    vec.reset(seed=7)
    for row in actions:
        for x, y in zip(one_thread.step(row)[:4], vec.step(row)[:4]):
            np.testing.assert_array_equal(x, y)


def test_bad_input_raises_with_volohms_message():
    with pytest.raises(ValueError, match="unknown built-in scenario 'moon'"):
        volohm.NavEnv("builtin:moon")
    with pytest.raises(ValueError, match="notify"):
        volohm.NavEnv(LAKE, notify="shout")
    with pytest.raises(ValueError, match="events_at_episode"):
        volohm.NavEnv(LAKE, events_at_episode=0)
    env = volohm.NavEnv(LAKE)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action 9 is out of range"):
        env.step(9)
    with pytest.raises(TypeError, match="must be an integer"):
        env.step(0.5)
    with pytest.raises(ValueError, match="unknown"):
        env.reset(options={"apply": True})
    vec = volohm.VecNavEnv(2, LAKE)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        vec.step(np.array([1, 2, 3]))
    with pytest.raises(ValueError, match=r"actions\[1\] = 7 is out of range"):
        vec.step(np.array([1, 7]))
    fresh = volohm.VecNavEnv(2, LAKE)
    fresh.reset(seed=0)
    # A refused batch moved no robot.
    np.testing.assert_array_equal(vec.step(np.array([1, 1]))[0],
                                  fresh.step(np.array([1, 1]))[0])
    with pytest.raises(RuntimeError, match="reset"):
        volohm.VecNavEnv(1, LAKE).step(np.array([0]))
    with pytest.raises(ValueError, match="events_at_episode"):
        volohm.VecNavEnv(1, LAKE, events_at_episode=0)
    with pytest.raises(ValueError, match="applied already"):
        env = volohm.NavEnv(LAKE, events_at_episode=1)
        env.reset(seed=0)
        env.reset(options={"apply_events": True})
