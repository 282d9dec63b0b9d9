"""volohm.VecFrozenLake against Gymnasium's vector API."""

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from gymnasium.vector.utils import batch_space

import volohm


def test_is_a_gymnasium_vector_env_with_batched_spaces():
    env = volohm.VecFrozenLake(8, map_name="8x8")
    assert isinstance(env, gymnasium.vector.VectorEnv)
    assert env.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert env.observation_space == batch_space(env.single_observation_space, 8)
    assert env.action_space == batch_space(env.single_action_space, 8)
    obs, info = env.reset(seed=0)
    assert obs.shape == (8,) and obs.dtype == np.int64
    assert env.observation_space.contains(obs)
    obs, rewards, terminated, truncated, info = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs)
    assert rewards.dtype == np.float64
    assert terminated.dtype == truncated.dtype == np.bool_


@pytest.mark.parametrize("lake", [{"map_name": "4x4"}, {"desc": ["SFH", "FFF", "HFG"]}])
def test_steps_as_gymnasiums_sync_vector_env_on_a_deterministic_lake(lake):
    """Without slipping the draws do not matter: every transition, reward,
    flag and NEXT_STEP autoreset must equal SyncVectorEnv's of FrozenLake-v1."""
    n, cap = 16, 12
    theirs = SyncVectorEnv(
        [
            lambda: gymnasium.make(
                "FrozenLake-v1", is_slippery=False, max_episode_steps=cap, **lake
            )
            for _ in range(n)
        ]
    )
    ours = volohm.VecFrozenLake(n, is_slippery=False, max_episode_steps=cap, **lake)
    a, _ = theirs.reset(seed=0)
    b, _ = ours.reset(seed=0)
    np.testing.assert_array_equal(a, b)
    rng = np.random.default_rng(1)
    ends = 0
    for step in range(500):
        actions = rng.integers(4, size=n)
        theirs_step = theirs.step(actions)[:4]
        ours_step = ours.step(actions)[:4]
        for x, y in zip(theirs_step, ours_step):
            np.testing.assert_array_equal(x, y, err_msg=f"step {step}")
        ends += int(np.sum(theirs_step[2] | theirs_step[3]))
    assert ends > 100


def test_seeds_decide_the_streams():
    def rollout(env, seed):
        obs = [env.reset(seed=seed)[0]]
        for _ in range(200):
            obs.append(env.step(np.full(env.num_envs, 2))[0])
        return np.array(obs)

    env = volohm.VecFrozenLake(32)
    first = rollout(env, 5)
    np.testing.assert_array_equal(rollout(env, 5), first)
    np.testing.assert_array_equal(rollout(volohm.VecFrozenLake(32), 5), first)
    assert not np.array_equal(rollout(env, 6), first)
    # Lake i is seeded with seed + i: a one-lake vector seeded so repeats it.
    for i in (0, 5, 31):
        np.testing.assert_array_equal(rollout(volohm.VecFrozenLake(1), 5 + i)[:, 0], first[:, i])
    with pytest.raises(RuntimeError, match="reset"):
        volohm.VecFrozenLake(2).step(np.array([0, 0]))


def test_an_om_event_at_reset_turns_cells_into_holes_everywhere():
    env = volohm.VecFrozenLake(4, is_slippery=False)
    env.reset(seed=0)
    _, info = env.reset(options={"om_event": [1]})
    assert info["om_event"] == [1]
    obs, rewards, terminated, _, _ = env.step(np.full(4, 2))
    np.testing.assert_array_equal(obs, [1] * 4)
    assert terminated.all() and not rewards.any()


def test_bad_actions_raise_with_volohms_message():
    env = volohm.VecFrozenLake(3)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions\[1\] = 9 is out of range"):
        env.step(np.array([0, 9, 1]))
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        env.step(np.array([0, 1]))
    with pytest.raises(ValueError, match="must be integers"):
        env.step(np.array([0.5, 1.0, 2.0]))
    with pytest.raises(ValueError, match="num_envs"):
        volohm.VecFrozenLake(0)
    with pytest.raises(ValueError, match="seeds for 3"):
        env.reset(seed=[1, 2])


def test_works_under_gymnasiums_vector_wrappers():
    from gymnasium.wrappers.vector import RecordEpisodeStatistics

    env = RecordEpisodeStatistics(volohm.VecFrozenLake(8, is_slippery=False))
    env.reset(seed=0)
    finished = 0
    for _ in range(50):
        _, _, terminated, truncated, info = env.step(np.full(8, 1))  # down: 4, 8, hole
        if "episode" in info:
            finished += int(info["_episode"].sum())
            assert np.all(info["episode"]["l"][info["_episode"]] == 3)
    assert finished > 50
