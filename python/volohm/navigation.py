"""The subgoal navigation environment of any volohm scenario, in Gymnasium's
API: a robot maps its world from lidar scans; the observation is its abstract
cell, an action the neighbour it drives to next (0 left, 1 down, 2 right,
3 up; 4-7 the diagonals in 8-connected scenarios). The goal ends an episode
with the goal reward, a hazard (a subgoal the belief or the truth refuses)
with the hazard reward. The belief persists across episodes, as the CLI's
learners keep it; a seeded reset starts afresh (an empty belief).

The scenario's change (its Om event) happens in the world when asked:
`reset(options={"apply_events": True})`, or `events_at_episode=k` (at the
k-th reset after a seeded one). The learner is not told of the true change:
`info["om_event"]` reports what the map's change detector confirmed at that
step, at the `notify` level: "cells" (each event's cells as (row, col,
"blocked" or "free")), "flag" (True) or "none" (nothing). `info` also has
the belief's changed cells, the outcome, hazards and collisions.
"""

import numbers

import numpy as np

from . import _gym
from ._data import data_dir as _data_dir
from ._volohm import NavEnvCore, NavRewards, VecNavEnvCore, nav_outcome_names
from ._common import (
    _action,
    _check_reset_options,
    _num_envs,
    _notify,
    _om_info,
    _vector_seeds,
)


def _rewards(goal, hazard, step):
    rewards = NavRewards()
    rewards.goal, rewards.hazard, rewards.step = float(goal), float(hazard), float(step)
    return rewards


def _check_events_at(events_at_episode):
    if events_at_episode is not None and (
        not isinstance(events_at_episode, numbers.Integral) or events_at_episode < 1
    ):
        raise ValueError(
            f"events_at_episode = {events_at_episode!r}; expected an integer >= 1"
        )


class NavEnv(_gym.Env):
    """One robot in a volohm scenario (builtin:NAME or a scenario file)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario="builtin:warehouse", render_mode=None, notify="cells",
                 events_at_episode=None, goal_reward=1.0, hazard_reward=0.0,
                 step_reward=0.0, data_dir=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode = {render_mode!r}; expected None or 'rgb_array'")
        _check_events_at(events_at_episode)
        self.render_mode = render_mode
        self.notify = _notify(notify)
        self.scenario = scenario
        self._core = NavEnvCore(scenario, _data_dir() if data_dir is None else data_dir,
                                _rewards(goal_reward, hazard_reward, step_reward),
                                events_at_episode or 0)
        self.max_episode_steps = self._core.max_steps
        self.observation_space = _gym.Discrete(self._core.n_states)
        self.action_space = _gym.Discrete(self._core.n_actions)
        self.shape = (self._core.rows, self._core.cols)
        self._has_world = False

    def _report(self, events):
        return _om_info(self.notify, events)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if options:
            _check_reset_options(options, ("apply_events",))
        world_seed = None
        if seed is not None or not self._has_world:  # a new world
            world_seed = int(self.np_random.integers(2**63))
            self._has_world = True
        state = self._core.reset(world_seed, bool((options or {}).get("apply_events")))
        info = {"events_applied": self._core.events_applied}
        info.update(self._report(self._core.take_reset_events()))
        return int(state), info

    def step(self, action):
        a = _action(action, self.action_space.n)
        state, reward, terminated, truncated, info = self._core.step(a)
        info.update(self._report(info.pop("om_events")))
        return int(state), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self._core.render(16)


class VecNavEnv(_gym.VectorEnv):
    """n robots in one scenario, stepped in one C++ call on up to `threads`
    threads (each robot its own world: results do not depend on the count);
    Gymnasium's vector API, autoreset NEXT_STEP. Robot i's world is seeded
    from seed + i. `info` has per-robot arrays: `outcome` (names; "reset" for
    an autoreset), `hazard`, `collision` and `om_event` (whether the map
    confirmed an Om event at that step)."""

    def __init__(self, num_envs, scenario="builtin:warehouse", events_at_episode=None,
                 goal_reward=1.0, hazard_reward=0.0, step_reward=0.0, data_dir=None,
                 threads=1):
        _check_events_at(events_at_episode)
        self.num_envs = _num_envs(num_envs)
        self._seeded = False
        self._core = VecNavEnvCore(self.num_envs, scenario,
                                   _data_dir() if data_dir is None else data_dir,
                                   _rewards(goal_reward, hazard_reward, step_reward),
                                   events_at_episode or 0, int(threads))
        first = self._core.env(0)
        self.single_observation_space = _gym.Discrete(first.n_states)
        self.single_action_space = _gym.Discrete(first.n_actions)
        self.observation_space = _gym.MultiDiscrete([first.n_states] * self.num_envs)
        self.action_space = _gym.MultiDiscrete([first.n_actions] * self.num_envs)
        self.metadata = {"autoreset_mode": _gym.NEXT_STEP}
        self.render_mode = None
        self._outcomes = np.array(list(nav_outcome_names) + ["reset"], dtype=object)

    def reset(self, *, seed=None, options=None):
        if options:
            _check_reset_options(options, ())
        seeds = _vector_seeds(seed, self.num_envs, self._seeded)
        self._seeded = True
        return self._core.reset(seeds or []), {}

    def step(self, actions):
        if not self._seeded:
            raise RuntimeError("step() before reset(): call reset() first")
        obs, rewards, terminated, truncated, outcome, hazard, collision, om_event = (
            self._core.step(np.asarray(actions)))
        info = {"outcome": self._outcomes[outcome], "hazard": hazard,
                "collision": collision, "om_event": om_event}
        return obs, rewards, terminated, truncated, info
