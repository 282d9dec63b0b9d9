// The environment contract over the RL kit's environments.
#include "tests/learning/environment_contract.h"

#include "core/frozen_lake_map.h"
#include "learning/frozen_lake.h"
#include "learning/maze_env.h"
#include "learning/sutton_barto.h"

namespace volohm::learning::testing {
namespace {

EnvironmentCase Lake(const std::string& name, const std::string& map,
                     bool slippery) {
  FrozenLakeOptions options;
  options.slippery = slippery;
  options.max_episode_steps = RegisteredStepCap(map);
  return {name,
          [map, options] {
            return std::make_shared<FrozenLake>(core::NamedFrozenLakeMap(map),
                                                options);
          },
          options.max_episode_steps};
}

EnvironmentCase BlockingMaze() {
  return {"BlockingMaze",
          [] {
            const SuttonBartoMaze maze = SuttonBartoMazes()[0];
            return std::make_shared<MazeEnv>(maze.before, maze.start,
                                             maze.goal);
          },
          0};
}

INSTANTIATE_TEST_SUITE_P(RlKit, EnvironmentContract,
                         ::testing::Values(Lake("FrozenLake4x4", "4x4", false),
                                           Lake("SlipperyLake4x4", "4x4", true),
                                           Lake("SlipperyLake8x8", "8x8", true),
                                           BlockingMaze()),
                         CaseName);

}  // namespace
}  // namespace volohm::learning::testing
