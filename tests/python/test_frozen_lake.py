"""volohm.FrozenLakeEnv against the real Gymnasium (../shared/third_party)."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import volohm

# Gymnasium's maps, a custom one, and one with two start tiles.
MAPS = [
    {"map_name": "4x4"},
    {"map_name": "8x8"},
    {"desc": ["SFH", "FFF", "HFG"]},
    {"desc": ["SFFS", "FHFF", "FFFG"]},
]
SETTINGS = [
    {"is_slippery": False},
    {"is_slippery": True},
    {"is_slippery": True, "success_rate": 0.75, "reward_schedule": (2, -1, 0)},
]


def run_both(kwargs, seed, steps=3000, cap=50):
    """Seeded random actions through Gymnasium's FrozenLake-v1 and volohm's."""
    theirs = gymnasium.make("FrozenLake-v1", max_episode_steps=cap, **kwargs)
    ours = volohm.FrozenLakeEnv(max_episode_steps=cap, **kwargs)
    actions = np.random.default_rng(seed + 1000).integers(4, size=steps)
    a, b = theirs.reset(seed=seed), ours.reset(seed=seed)
    pairs = [(a, b)]
    for action in actions:
        a, b = theirs.step(action), ours.step(action)
        pairs.append((a, b))
        if a[2] or a[3]:
            pairs.append((theirs.reset(), ours.reset()))
    return pairs


@pytest.mark.parametrize("lake", MAPS)
@pytest.mark.parametrize("settings", SETTINGS)
@pytest.mark.parametrize("seed", [0, 7])
def test_matches_gymnasium_transition_for_transition(lake, settings, seed):
    pairs = run_both({**lake, **settings}, seed)
    ends = 0
    for i, (theirs, ours) in enumerate(pairs):
        assert ours == theirs, f"transition {i}: volohm {ours} != gymnasium {theirs}"
        ends += len(theirs) == 5 and (theirs[2] or theirs[3])
    assert ends > 10  # many episodes, so resets are compared too


@pytest.mark.parametrize(
    "kwargs",
    [
        {},
        {"is_slippery": False, "map_name": "8x8"},
        {"desc": ["SFH", "FFF", "HFG"], "notify": "flag"},
        {"om_schedule": {"step": 3, "cells": [6]}},
    ],
)
def test_passes_gymnasiums_env_checker(kwargs):
    env = volohm.FrozenLakeEnv(**kwargs)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=True)


def test_the_same_seed_gives_the_same_trajectory_and_instances_do_not_share():
    def trajectory(env, seed, n=400):
        out = [env.reset(seed=seed)[0]]
        for _ in range(n):
            obs, _, terminated, truncated, _ = env.step(1)
            out.append(obs)
            if terminated or truncated:
                out.append(env.reset()[0])
        return out

    one, two = volohm.FrozenLakeEnv(), volohm.FrozenLakeEnv()
    first = trajectory(one, 3)
    assert trajectory(one, 3) == first
    assert trajectory(two, 3) == first
    assert trajectory(two, 4) != first
    # Each instance has its own stream: stepping one does not move another's.
    a, b = volohm.FrozenLakeEnv(), volohm.FrozenLakeEnv()
    a.reset(seed=5)
    b.reset(seed=5)
    for _ in range(30):
        a.step(1)  # b is not stepped: its stream must not move
    assert b.np_random.random() == np.random.Generator(
        np.random.PCG64(np.random.SeedSequence(5))
    ).random(2)[1]


def test_an_om_event_makes_holes_and_is_reported_at_the_notify_level():
    for notify, expected in [("cells", [1]), ("flag", True), ("none", None)]:
        env = volohm.FrozenLakeEnv(is_slippery=False, notify=notify)
        env.reset(seed=0)
        _, info = env.reset(options={"om_event": [(0, 1)]})
        assert info.get("om_event") == expected
        assert env.desc[0] == "SHFF"
        obs, reward, terminated, _, _ = env.step(2)  # right, into the new hole
        assert (obs, reward, terminated) == (1, 0.0, True)
        env.reset(seed=0)  # a seeded reset starts afresh
        assert env.desc[0] == "SFFF"


def test_a_scheduled_om_event_happens_at_its_step():
    env = volohm.FrozenLakeEnv(is_slippery=False, om_schedule={"step": 2, "cells": [2]})
    env.reset(seed=0)
    _, _, _, _, info = env.step(2)
    assert "om_event" not in info and env.desc[0] == "SFFF"
    obs, _, terminated, _, info = env.step(2)
    assert info["om_event"] == [2] and env.desc[0] == "SFHF"
    assert (obs, terminated) == (2, True)


@pytest.mark.parametrize(
    "make, error, message",
    [
        (lambda: volohm.FrozenLakeEnv().step(0), RuntimeError, "reset() first"),
        (lambda: volohm.FrozenLakeEnv(map_name="5x5"), ValueError, "unknown map_name"),
        (lambda: volohm.FrozenLakeEnv(desc=["FFF", "FFG"]), ValueError, "desc"),
        (lambda: volohm.FrozenLakeEnv(desc=["SFX", "FFG"]), ValueError, "desc"),
        (lambda: volohm.FrozenLakeEnv(success_rate=2), ValueError, "success_rate"),
        (lambda: volohm.FrozenLakeEnv(notify="loud"), ValueError, "notify"),
        (lambda: volohm.FrozenLakeEnv(max_episode_steps=0), ValueError, "max_episode_steps"),
        (
            lambda: volohm.FrozenLakeEnv(om_schedule={"step": 0, "cells": [1]}),
            ValueError,
            "om_schedule",
        ),
    ],
)
def test_bad_construction_raises_with_volohms_message(make, error, message):
    with pytest.raises(error, match=message.replace("(", r"\(").replace(")", r"\)")):
        make()


def test_bad_steps_and_options_raise_with_volohms_message():
    env = volohm.FrozenLakeEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="out of range"):
        env.step(7)
    with pytest.raises(ValueError, match="out of range"):
        env.step(-1)
    with pytest.raises(TypeError, match="must be an integer"):
        env.step(1.5)
    with pytest.raises(TypeError, match="must be an integer"):
        env.step("up")
    with pytest.raises(ValueError, match="unknown"):
        env.reset(options={"om_events": [1]})
    with pytest.raises(ValueError, match="outside the 4x4 map"):
        env.reset(options={"om_event": [16]})
    with pytest.raises(ValueError, match="outside the 4x4 map"):
        env.reset(options={"om_event": [(4, 0)]})
    with pytest.raises(ValueError, match="state index or a"):
        env.reset(options={"om_event": ["a"]})
    assert env.step(np.int64(1))[0] in range(16)  # still usable


def test_the_default_step_caps_are_gymnasiums_registered_ones():
    for ours, theirs, cap in [
        (volohm.FrozenLakeEnv(is_slippery=False), "FrozenLake-v1", 100),
        (volohm.FrozenLakeEnv(map_name="8x8", is_slippery=False), "FrozenLake8x8-v1", 200),
    ]:
        theirs = gymnasium.make(theirs, is_slippery=False)
        ours.reset(seed=0)
        theirs.reset(seed=0)
        for step in range(1, cap + 1):  # left into the wall: never an end
            a, b = ours.step(0), theirs.step(0)
            assert a == b
        assert a[3] and step == cap


def test_a_refused_action_moves_nothing_and_draws_nothing():
    ours = volohm.FrozenLakeEnv()
    theirs = gymnasium.make("FrozenLake-v1")
    ours.reset(seed=0)
    theirs.reset(seed=0)
    with pytest.raises(ValueError):
        ours.step(5)
    with pytest.raises(KeyError):
        theirs.step(5)
    for _ in range(30):
        assert ours.step(1) == theirs.step(1)


def test_an_om_event_may_not_cover_every_start():
    env = volohm.FrozenLakeEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="every start tile"):
        env.reset(options={"om_event": [0]})
    assert env.desc[0] == "SFFF"
    with pytest.raises(ValueError, match="every start tile"):
        volohm.FrozenLakeEnv(om_schedule={"step": 2, "cells": [0]})


def test_takes_gymnasiums_own_desc_array():
    theirs = gymnasium.make("FrozenLake-v1", map_name="8x8")
    ours = volohm.FrozenLakeEnv(desc=theirs.unwrapped.desc)
    assert ours.desc == volohm.MAPS["8x8"]
