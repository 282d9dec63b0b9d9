#include "learning/maze_env_3d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <deque>

#include "core/check.h"
#include "learning/agent_factory.h"
#include "learning/episode.h"

namespace volohm::learning {
namespace {

using core::Cell3;
using core::Grid3;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

int ActionOf(const MazeEnv3d& env, int dl, int dr, int dc) {
  for (int a = 0; a < env.NumActions(); ++a) {
    const core::Move3& m = env.MoveOf(a);
    if (m.dl == dl && m.dr == dr && m.dc == dc) return a;
  }
  return -1;
}

TEST(MazeEnv3d, MovesIn26DirectionsOrSix) {
  const Grid3<uint8_t> open(3, 3, 3, 0);
  EXPECT_EQ(MazeEnv3d(open, {1, 1, 1}, {0, 0, 0}).NumActions(), 26);
  EXPECT_EQ(MazeEnv3d(open, {1, 1, 1}, {0, 0, 0}, false).NumActions(), 6);
  MazeEnv3d env(open, {1, 1, 1}, {0, 0, 0});
  core::Rng rng(1);
  env.Reset(rng);
  const StepResult up = env.Step(ActionOf(env, 1, 1, 1), rng);
  EXPECT_EQ(env.CellOf(up.state), (Cell3{2, 2, 2}));
  EXPECT_FALSE(up.terminated);
  // Off the grid: stays.
  EXPECT_EQ(env.CellOf(env.Step(ActionOf(env, 1, 0, 0), rng).state),
            (Cell3{2, 2, 2}));
  env.Reset(rng);
  const StepResult goal = env.Step(ActionOf(env, -1, -1, -1), rng);
  EXPECT_TRUE(goal.terminated);
  EXPECT_EQ(goal.reward, 1.0);
}

TEST(MazeEnv3d, NeitherEntersAWallNorCutsItsEdge) {
  Grid3<uint8_t> walls(2, 2, 2, 0);
  walls.at({0, 1, 0}) = 1;
  MazeEnv3d env(walls, {0, 0, 0}, {1, 1, 1});
  core::Rng rng(1);
  env.Reset(rng);
  EXPECT_EQ(env.CellOf(env.Step(ActionOf(env, 0, 1, 0), rng).state),
            (Cell3{0, 0, 0}));  // into the wall
  EXPECT_EQ(env.CellOf(env.Step(ActionOf(env, 0, 1, 1), rng).state),
            (Cell3{0, 0, 0}));  // past its edge
  EXPECT_EQ(env.CellOf(env.Step(ActionOf(env, 1, 1, 1), rng).state),
            (Cell3{0, 0, 0}));  // past its corner
  EXPECT_EQ(env.CellOf(env.Step(ActionOf(env, 1, 0, 1), rng).state),
            (Cell3{1, 0, 1}));  // clear of it
}

TEST(MazeEnv3d, RefusesEndsInWallsAndWallsOfAnotherSize) {
  Grid3<uint8_t> walls(2, 2, 2, 0);
  walls.at({1, 1, 1}) = 1;
  EXPECT_THAT(
      [&] {
        MazeEnv3d(walls, {0, 0, 0}, {1, 1, 1});
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("the maze's goal (1,1,1) is not a free cell")));
  MazeEnv3d env(walls, {0, 0, 0}, {1, 0, 0});
  EXPECT_THAT([&] { env.SetWalls(Grid3<uint8_t>(2, 2, 3, 0)); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "the new walls are 2 x 2 x 3; expected 2 x 2 x 2")));
}

// The fewest moves from start to goal by the same move rule, breadth first.
int FewestMoves(const Grid3<uint8_t>& walls, Cell3 start, Cell3 goal) {
  std::vector<int> depth(walls.size(), -1);
  std::deque<Cell3> queue = {start};
  depth[walls.Index(start)] = 0;
  const auto free = [&](Cell3 c) { return walls.Contains(c) && !walls.at(c); };
  while (!queue.empty()) {
    const Cell3 c = queue.front();
    queue.pop_front();
    for (const core::Move3& m : core::Moves3(true)) {
      const Cell3 n = m.From(c);
      if (!core::MoveIsClear(c, m, free) || depth[walls.Index(n)] >= 0) {
        continue;
      }
      depth[walls.Index(n)] = depth[walls.Index(c)] + 1;
      queue.push_back(n);
    }
  }
  return depth[walls.Index(goal)];
}

// A floor with one gap between two layers of a 3 x 5 x 5 volume: the learner
// (Q-learning, epsilon 0.2, optimistic initial values so that every one of
// the 26 moves is tried: from zeros, 20,000 episodes still left it one move
// short) learns to fly to the gap and through it by a route of the fewest
// moves; then the gap moves (SetWalls) and it learns the new route.
TEST(MazeEnv3d, AQLearnerLearnsTheRouteOfFewestMovesAndANewOne) {
  Grid3<uint8_t> walls(3, 5, 5, 0);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) walls.at({1, r, c}) = 1;
  }
  walls.at({1, 4, 4}) = 0;
  const Cell3 start{0, 0, 0}, goal{2, 0, 0};
  MazeEnv3d env(walls, start, goal);
  AgentConfig config;
  config.fixed.epsilon = 0.2;
  config.learner.initial_q = 1.0;
  Agent agent = MakeAgent("fixed", env.NumStates(), env.NumActions(), config);
  core::Rng rng(5);
  const auto greedy_moves = [&] {
    int state = env.Reset(rng), moves = 0;
    for (; moves < 50; ++moves) {
      const StepResult r = env.Step(agent.learner().Greedy(state, rng), rng);
      state = r.state;
      if (r.terminated) return moves + 1;
    }
    return -1;
  };
  for (int e = 0; e < 2000; ++e) RunEpisode(env, agent, rng);
  EXPECT_EQ(greedy_moves(), FewestMoves(walls, start, goal));  // 10
  walls.at({1, 4, 4}) = 1;
  walls.at({1, 2, 0}) = 0;
  env.SetWalls(walls);
  for (int e = 0; e < 2000; ++e) RunEpisode(env, agent, rng);
  EXPECT_EQ(greedy_moves(), FewestMoves(walls, start, goal));  // 6
}

}  // namespace
}  // namespace volohm::learning
