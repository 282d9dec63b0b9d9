#include "learning/frozen_lake_values.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace volohm::learning {
namespace {

nlohmann::json Summary() {
  std::ifstream in(std::string(VOLOHM_SHARED_DATA) +
                   "/gymnasium/P_summary.json");
  EXPECT_TRUE(in.good());
  return nlohmann::json::parse(in);
}

FrozenLake Make(const std::string& map, bool slippery) {
  FrozenLakeOptions options;
  options.slippery = slippery;
  return FrozenLake(core::NamedFrozenLakeMap(map), options);
}

// Value iteration and finite-horizon DP reproduce P_summary.json.
TEST(FrozenLakeValues, ReproduceTheReferenceOptima) {
  const nlohmann::json summary = Summary();
  for (const std::string map : {"4x4", "8x8"}) {
    for (const bool slippery : {false, true}) {
      const auto& ref = summary[map + (slippery ? "/slippery" : "/det")];
      const FrozenLake env = Make(map, slippery);
      EXPECT_NEAR(OptimalSuccessProbability(env, ref["H"]),
                  ref["optimal_success_prob_within_H_steps"].get<double>(),
                  1e-9)
          << map << " slippery " << slippery;
      EXPECT_NEAR(OptimalValues(env, 0.99)[0],
                  ref["V*_start_gamma0.99"].get<double>(), 1e-9)
          << map;
      EXPECT_NEAR(OptimalValues(env, 0.95)[0],
                  ref["V*_start_gamma0.95"].get<double>(), 1e-9)
          << map;
      EXPECT_NEAR(OptimalValues(env, 1.0)[0],
                  ref["V*_start_gamma1_infinite_horizon"].get<double>(), 1e-8)
          << map;
    }
  }
}

TEST(FrozenLakeValues, GreedyPolicyOfTheOptimalQIsOptimal) {
  const FrozenLake env = Make("4x4", false);
  const auto v = OptimalValues(env, 0.99);
  QLearnerOptions options;
  options.tie_break = TieBreak::kFirst;
  QLearner q(16, 4, options);
  for (int s = 0; s < 16; ++s) {
    for (int a = 0; a < 4; ++a) {
      const auto* t = env.TransitionsBegin(s, a);
      q.set_q(s, a, t->reward + (t->terminated ? 0 : 0.99 * v[t->next_state]));
    }
  }
  EXPECT_NEAR(GreedySuccessProbability(env, q, 6), 1.0, 1e-12);
  GreedyRouteCheck check(16);
  EXPECT_TRUE(check.AlwaysReachesGoal(env, q, 6));
  EXPECT_FALSE(check.AlwaysReachesGoal(env, q, 5));
}

// The route check is the probability-1 case of the exact evaluation, on random
// Q-tables, for both tie rules. Each table is the optimal Q rounded coarsely
// plus random noise, so that ties are frequent and some tables are optimal and
// some are not.
TEST(FrozenLakeValues, RouteCheckAgreesWithExactEvaluation) {
  core::Rng rng(17);
  GreedyRouteCheck check(16);
  FrozenLake env = Make("4x4", false);
  const auto v = OptimalValues(env, 0.9);
  int positives = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    QLearnerOptions options;
    options.tie_break = trial % 2 ? TieBreak::kFirst : TieBreak::kRandom;
    QLearner q(16, 4, options);
    for (int s = 0; s < 16; ++s) {
      for (int a = 0; a < 4; ++a) {
        const auto* t = env.TransitionsBegin(s, a);
        const double optimal =
            t->reward + (t->terminated ? 0 : 0.9 * v[t->next_state]);
        q.set_q(s, a,
                std::round(optimal * 20) + (rng.UniformInt(4) == 0 ? 1 : 0));
      }
    }
    const int horizon = 6 + trial % 3;
    const bool exact = GreedySuccessProbability(env, q, horizon) >= 1 - 1e-12;
    ASSERT_EQ(check.AlwaysReachesGoal(env, q, horizon), exact)
        << "trial " << trial;
    positives += exact;
  }
  EXPECT_GT(positives, 100);
  EXPECT_LT(positives, 2900);
}

}  // namespace
}  // namespace volohm::learning
