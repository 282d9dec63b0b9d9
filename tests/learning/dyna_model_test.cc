#include "learning/dyna_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volohm::learning {
namespace {

TEST(DynaModel, PlanningReplaysTheRecordedTransition) {
  DynaOptions o;
  o.planning_steps = 50;
  DynaModel model(3, 2, o);
  QLearner q(3, 2, {});
  model.Record(0, 1, 1.0, 2, /*terminated=*/true, 1);
  core::Rng rng(1);
  model.Plan(q, 0.5, 1, rng);
  // Only (0, 1) was tried: 50 updates towards 1.
  EXPECT_NEAR(q.q(0, 1), 1.0 - std::pow(0.5, 50), 1e-12);
  EXPECT_DOUBLE_EQ(q.q(0, 0), 0.0);
}

TEST(DynaModel, PlusAddsABonusForLongUntriedPairs) {
  DynaOptions o;
  o.plus = true;
  o.kappa = 0.1;
  o.planning_steps = 200;
  DynaModel model(2, 2, o);
  QLearner q(2, 2, {});
  model.Record(0, 0, 0.0, 0, false, 1);
  core::Rng rng(2);
  model.Plan(q, 0.5, 101, rng);
  // Action 1 of state 0 was never tried: it is modelled as staying put with
  // reward kappa * sqrt(101), so planning pushes its value above the tried
  // action's bonus.
  EXPECT_GT(q.q(0, 1), 0.0);
  EXPECT_GT(q.q(0, 0), 0.0);  // tried 100 steps ago: bonus kappa * sqrt(100)
}

TEST(DynaOptions, DefaultIsValid) { EXPECT_NO_THROW(DynaOptions{}.Validate()); }

}  // namespace
}  // namespace volohm::learning
