"""Checks and conventions every volohm environment shares."""

import json
import numbers

import numpy as np

NOTIFY_LEVELS = ("none", "flag", "cells")


def _notify(notify):
    if notify not in NOTIFY_LEVELS:
        raise ValueError(
            f"notify = {notify!r}; expected one of {', '.join(NOTIFY_LEVELS)}"
        )
    return notify


def _om_info(notify, cells):
    """What `info` says of an Om event's cells at a notify level."""
    if not cells or notify == "none":
        return {}
    return {"om_event": list(cells) if notify == "cells" else True}


def _check_reset_options(options, allowed=("om_event",)):
    unknown = set(options) - set(allowed)
    if unknown:
        raise ValueError(
            f"reset options: unknown {sorted(unknown)}; expected {', '.join(allowed) or 'none'}"
        )


def _action(action, n=4):
    """The action as an int in [0, n), checked before anything moves."""
    if isinstance(action, (bool, np.bool_)) or not isinstance(
        action, (numbers.Integral, np.integer)
    ):
        raise TypeError(
            f"action must be an integer in [0, {n}), got {action!r} "
            f"({type(action).__name__})"
        )
    if not 0 <= action < n:
        raise ValueError(f"action {int(action)} is out of range; expected 0-{n - 1}")
    return int(action)


def _num_envs(num_envs):
    if not isinstance(num_envs, numbers.Integral) or num_envs < 1:
        raise ValueError(f"num_envs = {num_envs!r}; expected an integer >= 1")
    return int(num_envs)


def _vector_seeds(seed, num_envs, seeded):
    """A vector environment's seeds: seed + i for environment i (as
    SyncVectorEnv seeds its copies), a list as given, a random base when
    none was ever given, or None to keep the streams going."""
    if seed is None and not seeded:
        seed = int(np.random.SeedSequence().entropy % (2**62))
    if seed is None:
        return None
    if isinstance(seed, numbers.Integral):
        return [int(seed) + i for i in range(num_envs)]
    return [int(s) for s in seed]


def _config_text(config):
    """A config dict as the JSON text volohm's readers take ("" for none)."""
    if config is None:
        return ""
    if not isinstance(config, dict):
        raise TypeError(f"config must be a dict, got {type(config).__name__}")
    return json.dumps(config)
