"""replicate, navigate and compare from Python: the dicts their summary.json
files hold, equal to what the CLI writes."""

import json
import os
import subprocess

import pytest

import volohm

VOLOHM = os.environ.get("VOLOHM_BINARY", "volohm")


def cli_summary(tmp_path, *args):
    out = tmp_path / "out"
    subprocess.run([VOLOHM, *args, "--out", str(out), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL)
    return json.loads((out / "summary.json").read_text())


def without_timing(summary):
    summary = dict(summary)
    for key in ("timing", "version", "wall_seconds"):
        summary.pop(key, None)
    return summary


def test_replicate_returns_the_clis_summary(tmp_path):
    ours = volohm.replicate({"trials": 20, "seed": 3})
    theirs = cli_summary(tmp_path, "replicate", "--trials", "20", "--seed", "3")
    assert ours["command"] == "replicate"
    assert without_timing(ours) == without_timing(theirs)


def test_navigate_returns_the_clis_summary(tmp_path):
    config = {"controllers": "dstar,fixed", "seed": 2}
    ours = volohm.navigate("builtin:frozenlake4x4", config)
    (tmp_path / "c.json").write_text(json.dumps(config))
    theirs = cli_summary(tmp_path, "navigate", "--scenario", "builtin:frozenlake4x4",
                         "--config", str(tmp_path / "c.json"))
    assert ours["controllers"]["dstar"]["recovered"]
    for summary in (ours, theirs):
        for c in summary["controllers"].values():
            for key in ("compute_ms", "profile_ms"):
                c.pop(key, None)
    assert without_timing(ours) == without_timing(theirs)


def test_compare_runs_a_sweep():
    summary = volohm.compare(suite="sutton-barto", trials=2)
    assert summary["command"] == "compare"
    assert summary["config"]["trials"] == 2


def test_bad_experiments_raise_with_volohms_message():
    with pytest.raises(ValueError, match="unknown built-in scenario 'nowhere'"):
        volohm.navigate("builtin:nowhere")
    with pytest.raises(ValueError, match="unknown key 'trails'"):
        volohm.replicate({"trails": 5})
    with pytest.raises(ValueError, match="trials"):
        volohm.compare(suite="sutton-barto", trials=0)
    with pytest.raises(TypeError, match="config must be a dict"):
        volohm.replicate("trials: 5")
