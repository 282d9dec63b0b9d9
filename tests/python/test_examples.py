"""examples/python runs, and its two backends print the same statistics."""

import os
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"


def run(*args):
    return subprocess.run(
        [sys.executable, str(EXAMPLES / "three_agents.py"), *args],
        check=True, capture_output=True, text=True, env=os.environ,
    ).stdout


def test_three_agents_print_the_same_on_volohm_and_on_gymnasium():
    ours = run("--trials", "4")
    assert ours.count("episodes to converge after the event") == 3
    assert run("--trials", "4", "--gymnasium") == ours


def test_and_on_the_slippery_lake_where_the_streams_matter():
    ours = run("--trials", "2", "--slippery")
    assert run("--trials", "2", "--slippery", "--gymnasium") == ours
