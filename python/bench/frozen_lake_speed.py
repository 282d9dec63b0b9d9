"""FrozenLake steps per second from Python, in one run: Gymnasium's own
FrozenLake-v1 (gymnasium.make, its wrappers included), volohm.FrozenLakeEnv,
and volohm.VecFrozenLake(256) (steps of all lakes). Slippery 4x4, seeded
random actions; and the same batch stepped from C++ alone, for the ratio.

    PYTHONPATH=build/python:../shared/third_party/gymnasium-1.4.0 \
        /usr/bin/python3 python/bench/frozen_lake_speed.py
"""

import time

import numpy as np

import volohm
from volohm import _volohm


def single(env, n):
    """Steps per second of one environment; the actions drawn beforehand."""
    actions = np.random.default_rng(0).integers(4, size=n).tolist()
    env.reset(seed=0)
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    return n / (time.perf_counter() - start)


def batched(env, n):
    """Steps (of all environments) per second of a vector environment."""
    rows = n // env.num_envs
    actions = np.random.default_rng(0).integers(4, size=(rows, env.num_envs))
    env.reset(seed=0)
    start = time.perf_counter()
    for row in actions:
        env.step(row)
    return rows * env.num_envs / (time.perf_counter() - start)


def main():
    results = {}
    try:
        import gymnasium

        results["gymnasium FrozenLake-v1"] = single(gymnasium.make("FrozenLake-v1"), 200_000)
    except ImportError:
        print("gymnasium not importable: its row is left out")
    results["volohm.FrozenLakeEnv"] = single(volohm.FrozenLakeEnv(), 200_000)
    results["volohm.VecFrozenLake(256)"] = batched(volohm.VecFrozenLake(256), 25_600_000)
    results["the same batch from C++ alone"] = 25_600_000 / _volohm.time_vec_frozen_lake(
        256, 100_000
    )
    for name, steps in results.items():
        print(f"{name:30s} {steps / 1e6:8.2f} M steps/s")
    python, cpp = results["volohm.VecFrozenLake(256)"], results["the same batch from C++ alone"]
    print(f"VecFrozenLake(256) from Python: {100 * python / cpp:.0f}% of the C++ rate")
    if "gymnasium FrozenLake-v1" in results:
        ratio = results["volohm.FrozenLakeEnv"] / results["gymnasium FrozenLake-v1"]
        print(f"FrozenLakeEnv.step: {ratio:.1f}x Gymnasium's FrozenLake-v1")


if __name__ == "__main__":
    main()
