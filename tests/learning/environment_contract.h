// The contract every tabular environment passes (house style 11), run over
// each implementation by the test of its layer: FrozenLake and MazeEnv
// (tests/learning), the subgoal navigation environment (tests/navigation).
// A case names the environment, makes fresh copies of it, and states its
// step cap (0: episodes end only at a terminal state).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/rng.h"
#include "learning/environment.h"

namespace volohm::learning::testing {

struct EnvironmentCase {
  std::string name;
  // A fresh environment (it may own what it borrows: a world, a map).
  std::function<std::shared_ptr<Environment>()> make;
  int step_cap = 0;
};

// gtest prints a case by its name.
inline void PrintTo(const EnvironmentCase& c, std::ostream* out) {
  *out << c.name;
}

inline std::string CaseName(
    const ::testing::TestParamInfo<EnvironmentCase>& info) {
  return info.param.name;
}

class EnvironmentContract : public ::testing::TestWithParam<EnvironmentCase> {
 protected:
  // Random actions from a reset until the episode ends or `limit` steps.
  std::vector<StepResult> Walk(Environment& env, core::Rng& rng, int limit) {
    std::vector<StepResult> steps;
    env.Reset(rng);
    for (int i = 0; i < limit; ++i) {
      steps.push_back(env.Step(rng.UniformInt(env.NumActions()), rng));
      if (steps.back().terminated || steps.back().truncated) break;
    }
    return steps;
  }
  // Long enough for a capped episode to end, and for an uncapped walk to
  // cross a small maze many times.
  int Limit() const {
    return GetParam().step_cap > 0 ? GetParam().step_cap + 1 : 2000;
  }
};

TEST_P(EnvironmentContract, HasStatesAndActions) {
  const auto env = GetParam().make();
  EXPECT_GT(env->NumStates(), 0);
  EXPECT_GT(env->NumActions(), 0);
}

TEST_P(EnvironmentContract, ResetsToAStateInRange) {
  const auto env = GetParam().make();
  core::Rng rng(11);
  for (int i = 0; i < 20; ++i) {
    const int state = env->Reset(rng);
    EXPECT_GE(state, 0);
    EXPECT_LT(state, env->NumStates());
  }
}

TEST_P(EnvironmentContract, StepsStayInRangeWithFiniteRewards) {
  const auto env = GetParam().make();
  core::Rng rng(12);
  for (int episode = 0; episode < 10; ++episode) {
    for (const StepResult& step : Walk(*env, rng, Limit())) {
      EXPECT_GE(step.state, 0);
      EXPECT_LT(step.state, env->NumStates());
      EXPECT_TRUE(std::isfinite(step.reward));
      EXPECT_FALSE(step.terminated && step.truncated)
          << "truncated means the cap came first";
    }
  }
}

TEST_P(EnvironmentContract, EveryEpisodeEndsByItsStepCap) {
  if (GetParam().step_cap == 0) GTEST_SKIP() << "no step cap";
  const auto env = GetParam().make();
  core::Rng rng(13);
  for (int episode = 0; episode < 10; ++episode) {
    const std::vector<StepResult> steps = Walk(*env, rng, Limit());
    ASSERT_LE(static_cast<int>(steps.size()), GetParam().step_cap);
    EXPECT_TRUE(steps.back().terminated || steps.back().truncated);
    if (steps.back().truncated) {
      EXPECT_EQ(static_cast<int>(steps.size()), GetParam().step_cap);
    }
  }
}

TEST_P(EnvironmentContract, TheSameSeedGivesTheSameEpisodes) {
  const auto a = GetParam().make();
  const auto b = GetParam().make();
  core::Rng rng_a(14), rng_b(14);
  for (int episode = 0; episode < 5; ++episode) {
    const std::vector<StepResult> x = Walk(*a, rng_a, Limit());
    const std::vector<StepResult> y = Walk(*b, rng_b, Limit());
    ASSERT_EQ(x.size(), y.size()) << "episode " << episode;
    for (size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].state, y[i].state);
      EXPECT_EQ(x[i].reward, y[i].reward);
      EXPECT_EQ(x[i].terminated, y[i].terminated);
      EXPECT_EQ(x[i].truncated, y[i].truncated);
    }
  }
}

TEST_P(EnvironmentContract, AResetAfterTheEndStartsAfresh) {
  const auto env = GetParam().make();
  core::Rng rng(15);
  Walk(*env, rng, Limit());
  const int state = env->Reset(rng);
  EXPECT_GE(state, 0);
  EXPECT_LT(state, env->NumStates());
  const StepResult step = env->Step(0, rng);
  EXPECT_FALSE(step.truncated && GetParam().step_cap > 1)
      << "the step count starts again at a reset";
}

}  // namespace volohm::learning::testing
