"""The experiments as library calls: each returns the dict its summary.json
holds (the CLI's `--out` files, pictures and traces are not written)."""

import json

from . import _volohm
from ._common import _config_text
from ._data import data_dir as _data_dir


def replicate(config=None):
    """The paper's FrozenLake experiment; `config`: the keys of
    `volohm replicate --config` (e.g. {"trials": 100, "agents": "all"})."""
    return json.loads(_volohm.replicate(_config_text(config)))


def navigate(scenario="builtin:warehouse", config=None, data_dir=None):
    """One scenario (builtin:NAME or a scenario file) and its controllers;
    `config`: the keys of `volohm navigate --config` (seed, controllers,
    planner, learner, ...)."""
    data_dir = _data_dir() if data_dir is None else data_dir
    return json.loads(_volohm.navigate(scenario, _config_text(config), data_dir))


def compare(suite="", scenarios="", controllers="", trials=20, seed=1, threads=1,
            episodes=0, notify="", config="", data_dir=None):
    """A compare sweep (no run store): the keys of `volohm compare`'s flags;
    `config` is a navigate config file's path."""
    options = _volohm.CompareOptions()
    options.suite, options.scenarios, options.controllers = suite, scenarios, controllers
    options.trials, options.seed, options.threads = int(trials), int(seed), int(threads)
    options.episodes, options.notify, options.config = int(episodes), notify, config
    data_dir = _data_dir() if data_dir is None else data_dir
    if data_dir:
        options.data_dir = data_dir
    return json.loads(_volohm.compare(options))


__all__ = ["replicate", "navigate", "compare"]
