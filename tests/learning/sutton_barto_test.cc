#include "learning/sutton_barto.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include "core/rng.h"
#include "learning/maze_env.h"

namespace volohm::learning {
namespace {

TEST(MazeEnv, WallsAndEdgesLeaveTheAgentWhereItIs) {
  MazeEnv env({"..", "#."}, {0, 0}, {1, 1});
  core::Rng rng(1);
  EXPECT_EQ(env.Reset(rng), 0);
  EXPECT_EQ(env.Step(0, rng).state, 0);  // left: the edge
  EXPECT_EQ(env.Step(1, rng).state, 0);  // down: the wall
  EXPECT_EQ(env.Step(2, rng).state, 1);  // right
  const StepResult goal = env.Step(1, rng);
  EXPECT_EQ(goal.state, 3);
  EXPECT_TRUE(goal.terminated);
  EXPECT_EQ(goal.reward, 1.0);
  env.SetWalls({"..", ".."});
  env.Reset(rng);
  EXPECT_EQ(env.Step(1, rng).state, 2);  // the wall is gone
  EXPECT_THROW(env.SetWalls({"..."}), core::InputError);
  EXPECT_THROW(MazeEnv({"#."}, {0, 0}, {0, 1}), core::InputError);
}

TEST(SuttonBarto, TheMazesChangeAsInTheBook) {
  const auto mazes = SuttonBartoMazes();
  ASSERT_EQ(mazes.size(), 2u);
  EXPECT_EQ(mazes[0].name, "blocking");
  EXPECT_EQ(mazes[0].before[3], "########.");  // gap on the right
  EXPECT_EQ(mazes[0].after[3], ".########");   // then on the left
  EXPECT_EQ(mazes[0].change_step, 1000);
  EXPECT_EQ(mazes[0].total_steps, 3000);
  EXPECT_EQ(mazes[1].before[3], ".########");
  EXPECT_EQ(mazes[1].after[3], ".#######.");  // a shortcut opens
  EXPECT_EQ(mazes[1].change_step, 3000);
  EXPECT_EQ(mazes[1].total_steps, 6000);
}

TEST(SuttonBarto, ARunIsSeededAndItsCumulativeRewardNeverFalls) {
  const SuttonBartoMaze maze = SuttonBartoMazes()[0];
  const auto a = RunMazeStepwise(maze, "dyna-q", 3);
  EXPECT_EQ(a, RunMazeStepwise(maze, "dyna-q", 3));
  EXPECT_NE(a, RunMazeStepwise(maze, "dyna-q", 4));
  ASSERT_EQ(a.size(), 3000u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_GT(a.back(), 50);  // it learns: the short route is 16 steps
}

}  // namespace
}  // namespace volohm::learning
