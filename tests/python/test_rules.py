"""volohm.ExplorationRule: volohm's rules for learners written in Python."""

import pytest

import volohm


OM_EVENT = {"volitional": {"trigger": "om-event"}}


def test_the_volitional_rule_spikes_at_an_om_event_then_decays():
    rule = volohm.ExplorationRule("volitional", n_states=16, config=OM_EVENT)
    floor = rule.begin_episode()[0]
    rule.on_episode_end(1.0)
    rule.on_om_event()
    spiked = rule.begin_episode()[0]
    assert spiked > floor and rule.triggers == 1
    previous = spiked
    for _ in range(20):
        rule.on_episode_end(0.0)
        epsilon = rule.begin_episode()[0]
        assert floor <= epsilon <= previous
        previous = epsilon
    assert previous < spiked


def test_the_papers_rule_spikes_when_the_return_drops_after_mastery():
    rule = volohm.ExplorationRule("volitional")  # trigger: drop (the paper's)
    rule.on_om_event()
    floor = rule.begin_episode()[0]
    assert rule.triggers == 0  # it does not listen to Om events
    rule.on_mastery()
    for _ in range(5):
        rule.on_episode_end(1.0)
    for _ in range(5):
        rule.on_episode_end(0.0)  # the window's mean falls below 0.2
    assert rule.triggers == 1 and rule.begin_episode()[0] > floor


def test_config_sets_the_rule_and_fixed_never_moves():
    rule = volohm.ExplorationRule(
        "volitional", config={"volitional": {"spike": 0.5, "trigger": "om-event"}}
    )
    rule.on_om_event()
    assert rule.begin_episode()[0] == pytest.approx(0.5)
    fixed = volohm.ExplorationRule("fixed", config={"fixed": {"epsilon": 0.2}})
    fixed.on_om_event([3])
    for _ in range(5):
        assert fixed.begin_episode() == (pytest.approx(0.2), pytest.approx(0.1))
        fixed.on_episode_end(0.0)


def test_volitional_local_spikes_near_the_cells_only():
    rule = volohm.ExplorationRule("volitional-local", n_states=16, config=OM_EVENT)
    rule.on_om_event([5])
    assert rule.per_step
    assert rule.epsilon(5) > rule.epsilon(15)
    with pytest.raises(ValueError, match="pass state"):
        rule.epsilon()


def test_every_agent_name_makes_a_rule():
    assert "volitional" in volohm.agent_names()
    for name in volohm.agent_names():
        rule = volohm.ExplorationRule(name, n_states=4)
        epsilon, _ = rule.begin_episode()
        assert 0 <= epsilon <= 1, name


def test_bad_rules_raise_with_volohms_message():
    with pytest.raises(ValueError, match="unknown agent 'greedy'"):
        volohm.ExplorationRule("greedy")
    with pytest.raises(ValueError, match="unknown key 'spike'"):
        volohm.ExplorationRule("volitional", config={"spike": 1})
    with pytest.raises(ValueError, match="n_states = 0"):
        volohm.ExplorationRule("fixed", n_states=0)
    with pytest.raises(ValueError, match="outside"):
        volohm.ExplorationRule("volitional-local", n_states=4).on_om_event([9])
    with pytest.raises(TypeError, match="config must be a dict"):
        volohm.ExplorationRule("fixed", config="spike: 1")
