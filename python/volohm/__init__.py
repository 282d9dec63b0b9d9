"""volohm from Python: Gymnasium environments stepped in C++.

    import volohm
    env = volohm.FrozenLakeEnv(is_slippery=False)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(2)
"""

from ._data import data_dir
from .experiments import compare, navigate, replicate
from .frozen_lake import MAPS, FrozenLakeEnv, VecFrozenLake
from .navigation import NavEnv, VecNavEnv
from .rules import ExplorationRule, agent_names

__all__ = [
    "MAPS",
    "FrozenLakeEnv",
    "VecFrozenLake",
    "NavEnv",
    "VecNavEnv",
    "ExplorationRule",
    "agent_names",
    "replicate",
    "navigate",
    "compare",
    "data_dir",
]
