// Over 20 seeds of the lifted lake, the hybrid (the learner whose values the
// planner's new route re-seeds) recovers in fewer episodes than the learner
// alone, as a median. About 10 s: label `slow`.
#include <gtest/gtest.h>

#include "core/statistics.h"
#include "learning/nav_experiment.h"

namespace volohm::learning {
namespace {

TEST(NavigationOverSeeds, HybridRecoversInFewerEpisodesThanTheLearnerAlone) {
  std::vector<double> learner, hybrid;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    NavOptions options;
    options.scenario = BuiltinScenario("frozenlake4x4", VOLOHM_SHARED_DATA);
    options.controllers = ParseNavControllers("learner,hybrid");
    options.seed = seed;
    const NavResult r = RunNavigation(options);
    // A run that does not recover counts at the budget (censored).
    const auto episodes = [&](const NavControllerResult& c) {
      return c.recovered ? c.recovery_episodes : options.scenario.episodes;
    };
    learner.push_back(episodes(r.controllers[0]));
    hybrid.push_back(episodes(r.controllers[1]));
  }
  EXPECT_LT(core::Median(hybrid), core::Median(learner));
}

}  // namespace
}  // namespace volohm::learning
