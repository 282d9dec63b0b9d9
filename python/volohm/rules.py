"""volohm's exploration rules for learners written in Python.

    rule = volohm.ExplorationRule("volitional", n_states=16)
    epsilon, alpha = rule.begin_episode(alpha=0.1)
    ...                              # act epsilon-greedily, learn
    rule.on_episode_end(episode_return)
    rule.on_om_event(cells)          # the map changed (cells: optional)
"""

from ._common import _config_text
from ._volohm import ExplorationRuleCore, agent_names


class ExplorationRule:
    """One of volohm's rules (`agent_names()`: fixed, random, volitional,
    volitional-local, vdbe, ph-reset; the Dyna agents' fixed epsilon), set by
    `config`: the agent keys of a volohm config (learner, fixed, random,
    volitional, vdbe, ph_reset, dyna), e.g. {"volitional": {"spike": 0.8}}."""

    def __init__(self, name="volitional", n_states=16, n_actions=4, config=None, seed=0):
        self._rule = ExplorationRuleCore(
            name, int(n_states), int(n_actions), _config_text(config), int(seed)
        )

    name = property(lambda self: self._rule.name)
    per_step = property(lambda self: self._rule.per_step, doc="epsilon per state")
    triggers = property(lambda self: self._rule.triggers, doc="detector firings")

    def begin_episode(self, alpha=0.1):
        """The episode's (epsilon, alpha)."""
        return self._rule.begin_episode(float(alpha))

    def epsilon(self, state=None):
        """Epsilon now (per-step rules: in `state`)."""
        return self._rule.epsilon(None if state is None else int(state))

    def on_episode_end(self, episode_return, steps=0):
        self._rule.end_episode(float(episode_return), int(steps))

    def on_om_event(self, cells=None):
        """An Om event: the map changed (at these states, when known)."""
        self._rule.om_event(None if cells is None else [int(c) for c in cells])

    def on_mastery(self):
        """The task is mastered: drop detectors may arm."""
        self._rule.mastery()

    def after_update(self, state, scaled_td_error):
        """Per-step rules (vdbe): the update alpha * TD error just made."""
        self._rule.after_update(int(state), float(scaled_td_error))


__all__ = ["ExplorationRule", "agent_names"]
