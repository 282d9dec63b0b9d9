// The environment contract over the RL kit's environments.
#include "tests/learning/environment_contract.h"

#include "core/frozen_lake_map.h"
#include "learning/frozen_lake.h"
#include "learning/maze_env.h"
#include "learning/maze_env_3d.h"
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

// A 3 x 4 x 5 flight maze: a floor of walls with one gap between its layers.
EnvironmentCase FlightMaze() {
  return {"FlightMaze3d",
          [] {
            core::Grid3<uint8_t> walls(3, 4, 5, 0);
            for (int r = 0; r < 4; ++r) {
              for (int c = 0; c < 5; ++c) walls.at({1, r, c}) = 1;
            }
            walls.at({1, 3, 4}) = 0;
            return std::make_shared<MazeEnv3d>(walls, core::Cell3{0, 0, 0},
                                               core::Cell3{2, 0, 0});
          },
          0};
}

INSTANTIATE_TEST_SUITE_P(RlKit, EnvironmentContract,
                         ::testing::Values(Lake("FrozenLake4x4", "4x4", false),
                                           Lake("SlipperyLake4x4", "4x4", true),
                                           Lake("SlipperyLake8x8", "8x8", true),
                                           BlockingMaze(), FlightMaze()),
                         CaseName);

}  // namespace
}  // namespace volohm::learning::testing
