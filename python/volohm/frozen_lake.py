"""Gymnasium's FrozenLake-v1, stepped in C++, with the Om event.

`FrozenLakeEnv` takes Gymnasium's arguments and follows its random stream
exactly: every reset and step draws one uniform from the environment's
`np_random`, as Gymnasium's `categorical_sample` does, and the C++ lake picks
the transition with it. With `max_episode_steps` (Gymnasium registers 100 for
4x4 and 200 for 8x8) it truncates as `gymnasium.make`'s TimeLimit does, so
`FrozenLakeEnv(map_name="8x8")` steps as `gymnasium.make("FrozenLake8x8-v1")`.

The Om event (the paper's change of the lake): cells that become holes,
`reset(options={"om_event": cells})` between episodes, or scheduled with
`om_schedule={"step": k, "cells": cells}` at the k-th step of the
environment's life (before its transition). `info["om_event"]` reports it at
the reset or step where it happens, at the `notify` level: "cells" (the
cells, as state indices), "flag" (True) or "none" (nothing). A reset with a
seed starts afresh: the original lake and the schedule again.
"""

import numbers

import numpy as np

from . import _gym
from ._common import (
    _action,
    _check_reset_options,
    _num_envs,
    _notify,
    _om_info,
    _vector_seeds,
)
from ._volohm import FrozenLakeCore, VecFrozenLakeCore

# Gymnasium's named maps.
MAPS = {
    "4x4": ["SFFF", "FHFH", "FFFH", "HFFG"],
    "8x8": [
        "SFFFFFFF",
        "FFFFFFFF",
        "FFFHFFFF",
        "FFFFFHFF",
        "FFFHFFFF",
        "FHHFFFHF",
        "FHFFHFHF",
        "FFFHFFFG",
    ],
}


def _text(tile):
    return tile.decode() if isinstance(tile, (bytes, np.bytes_)) else str(tile)


def _desc(desc, map_name):
    """Rows of S/F/H/G from Gymnasium's forms: strings, bytes, or a 2-D
    array of characters (an env's `unwrapped.desc`)."""
    if desc is None:
        if map_name not in MAPS:
            raise ValueError(
                f"unknown map_name {map_name!r}; expected one of "
                f"{', '.join(MAPS)}, or a desc"
            )
        return list(MAPS[map_name])
    rows = []
    for row in desc:
        if isinstance(row, (str, bytes, np.bytes_)):
            rows.append(_text(row))
        else:
            rows.append("".join(_text(tile) for tile in row))
    return rows


def _schedule(reward_schedule):
    if len(reward_schedule) != 3:
        raise ValueError(
            f"reward_schedule = {reward_schedule!r}; expected 3 rewards (goal, hole, frozen)"
        )
    return tuple(float(r) for r in reward_schedule)


def _step_cap(max_episode_steps, desc, map_name):
    if max_episode_steps is None:
        return 200 if desc is None and map_name == "8x8" else 100
    if not isinstance(max_episode_steps, numbers.Integral) or max_episode_steps < 1:
        raise ValueError(
            f"max_episode_steps = {max_episode_steps!r}; expected an integer >= 1"
        )
    return int(max_episode_steps)


def _cells(cells, rows, cols, what):
    """State indices from ints or (row, col) pairs, checked against the map."""
    out = []
    try:
        items = list(cells)
    except TypeError:
        raise ValueError(f"{what}: expected a list of cells, got {cells!r}") from None
    for cell in items:
        if isinstance(cell, numbers.Integral) and not isinstance(cell, bool):
            index = int(cell)
        elif (
            isinstance(cell, (tuple, list, np.ndarray))
            and len(cell) == 2
            and all(isinstance(v, numbers.Integral) for v in cell)
        ):
            r, c = int(cell[0]), int(cell[1])
            if not (0 <= r < rows and 0 <= c < cols):
                raise ValueError(
                    f"{what}: cell {tuple(cell)} lies outside the {rows}x{cols} map"
                )
            index = r * cols + c
        else:
            raise ValueError(
                f"{what}: a cell is a state index or a (row, col) pair, got {cell!r}"
            )
        if not 0 <= index < rows * cols:
            raise ValueError(
                f"{what}: cell {index} lies outside the {rows}x{cols} map"
            )
        out.append(index)
    return out


class FrozenLakeEnv(_gym.Env):
    """Gymnasium's FrozenLake-v1 (its arguments and random stream), in C++."""

    metadata = {"render_modes": ["ansi"], "render_fps": 4}

    def __init__(
        self,
        render_mode=None,
        desc=None,
        map_name="4x4",
        is_slippery=True,
        success_rate=1.0 / 3.0,
        reward_schedule=(1, 0, 0),
        max_episode_steps=None,
        notify="cells",
        om_schedule=None,
    ):
        if render_mode not in (None, "ansi"):
            raise ValueError(
                f"render_mode = {render_mode!r}; expected None or 'ansi'"
            )
        self.render_mode = render_mode
        self._desc0 = _desc(desc, map_name)
        self._options = (bool(is_slippery), float(success_rate), _schedule(reward_schedule))
        # Gymnasium returns the schedule's own values: ints for (1, 0, 0).
        self._int_rewards = all(isinstance(r, numbers.Integral) for r in reward_schedule)
        self._core = FrozenLakeCore(self._desc0, *self._options)
        self.nrow, self.ncol = len(self._desc0), len(self._desc0[0])
        self.max_episode_steps = _step_cap(max_episode_steps, desc, map_name)
        self.notify = _notify(notify)
        self._schedule = None
        if om_schedule is not None:
            if not isinstance(om_schedule, dict) or set(om_schedule) != {
                "step",
                "cells",
            }:
                raise ValueError(
                    "om_schedule: expected {'step': k, 'cells': [...]}, got "
                    f"{om_schedule!r}"
                )
            step = om_schedule["step"]
            if not isinstance(step, numbers.Integral) or step < 1:
                raise ValueError(f"om_schedule: step = {step!r}; expected >= 1")
            self._schedule = (
                int(step),
                _cells(om_schedule["cells"], self.nrow, self.ncol, "om_schedule"),
            )
            # Checked now (it may not cover every start), not at its step.
            FrozenLakeCore(self._desc0, *self._options).set_holes(self._schedule[1])
        self.observation_space = _gym.Discrete(self.nrow * self.ncol)
        self.action_space = _gym.Discrete(4)
        self._life_steps = 0
        self._elapsed = 0
        self._needs_reset = True

    def _report(self, cells):
        return _om_info(self.notify, cells)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if seed is not None:  # afresh: the original lake, the schedule again
            self._core = FrozenLakeCore(self._desc0, *self._options)
            self._life_steps = 0
        info = {"prob": 1}
        if options:
            _check_reset_options(options)
            cells = _cells(options["om_event"], self.nrow, self.ncol, "om_event")
            self._core.set_holes(cells)
            info.update(self._report(cells))
        state = self._core.reset(self.np_random.random())
        self._elapsed = 0
        self._needs_reset = False
        return int(state), info

    def step(self, action):
        a = _action(action)
        if self._needs_reset:
            raise RuntimeError("step() before reset(): call reset() first")
        info = {}
        self._life_steps += 1
        if self._schedule is not None and self._life_steps == self._schedule[0]:
            self._core.set_holes(self._schedule[1])
            info.update(self._report(self._schedule[1]))
        state, reward, terminated, prob = self._core.step(a, self.np_random.random())
        if self._int_rewards:
            reward = int(reward)
        self._elapsed += 1
        truncated = self._elapsed >= self.max_episode_steps
        info["prob"] = prob
        return int(state), reward, bool(terminated), truncated, info

    @property
    def desc(self):
        """The lake as it is now (rows of S, F, H, G)."""
        return self._core.desc

    def render(self):
        if self.render_mode != "ansi":
            return None
        rows = [list(row) for row in self._core.desc]
        r, c = divmod(self._core.state, self.ncol)
        rows[r][c] = "*"
        return "\n".join("".join(row) for row in rows) + "\n"


class VecFrozenLake(_gym.VectorEnv):
    """n FrozenLakes stepped in one C++ call (Gymnasium's vector API).

    Autoreset is Gymnasium's default, NEXT_STEP: the step after a lake's
    episode ends resets it (its action ignored, reward 0, both flags False).
    Each lake has its own random stream, seeded with seed + i, as
    SyncVectorEnv seeds its copies (a C++ stream, not numpy's: batches do not
    follow Gymnasium's single-environment stream).
    """

    def __init__(
        self,
        num_envs,
        desc=None,
        map_name="4x4",
        is_slippery=True,
        success_rate=1.0 / 3.0,
        reward_schedule=(1, 0, 0),
        max_episode_steps=None,
    ):
        rows = _desc(desc, map_name)
        self.num_envs = _num_envs(num_envs)
        self._core = VecFrozenLakeCore(
            self.num_envs,
            rows,
            bool(is_slippery),
            float(success_rate),
            _schedule(reward_schedule),
            _step_cap(max_episode_steps, desc, map_name),
        )
        self._nrow, self._ncol = len(rows), len(rows[0])
        n_states = self._nrow * self._ncol
        self.single_observation_space = _gym.Discrete(n_states)
        self.single_action_space = _gym.Discrete(4)
        self.observation_space = _gym.MultiDiscrete([n_states] * self.num_envs)
        self.action_space = _gym.MultiDiscrete([4] * self.num_envs)
        self.metadata = {"autoreset_mode": _gym.NEXT_STEP}
        self.render_mode = None
        self._seeded = False  # reset() has run

    def reset(self, *, seed=None, options=None):
        if options:
            _check_reset_options(options)
        seeds = _vector_seeds(seed, self.num_envs, self._seeded)
        if seeds is not None:
            self._core.seed(seeds)
            self._seeded = True
        info = {}
        if options:
            cells = _cells(options["om_event"], self._nrow, self._ncol, "om_event")
            self._core.set_holes(cells)
            info["om_event"] = cells
        return self._core.reset(), info

    def step(self, actions):
        if not self._seeded:
            raise RuntimeError("step() before reset(): call reset() first")
        obs, rewards, terminated, truncated = self._core.step(np.asarray(actions))
        return obs, rewards, terminated, truncated, {}
