// Over 20 seeds, the hybrid (the learner whose values the planner's new
// route re-seeds) recovers in fewer episodes than the learner alone, as a
// median: on the lifted lake (about 3 s) and the warehouse (about 50 s on 2
// cores). Label `slow`.
#include <gtest/gtest.h>

#include "core/parallel.h"
#include "core/statistics.h"
#include "navigation/builtin_scenarios.h"
#include "navigation/run_navigation.h"

namespace volohm::navigation {
namespace {

class NavigationOverSeeds : public ::testing::TestWithParam<std::string> {};

TEST_P(NavigationOverSeeds, HybridRecoversInFewerEpisodesThanTheLearnerAlone) {
  constexpr int kSeeds = 20;
  std::vector<double> learner(kSeeds), hybrid(kSeeds);
  core::ParallelFor(kSeeds, 2, [&](int i) {
    NavOptions options;
    options.scenario = BuiltinScenario(GetParam(), VOLOHM_SHARED_DATA);
    options.controllers = ParseNavControllers("learner,hybrid");
    options.seed = static_cast<uint64_t>(i + 1);
    const NavResult r = RunNavigation(options);
    // A run that does not recover counts past the budget (censored).
    const auto episodes = [&](const NavControllerResult& c) {
      return c.recovered ? c.recovery_episodes : options.scenario.episodes + 1;
    };
    learner[i] = episodes(r.controllers[0]);
    hybrid[i] = episodes(r.controllers[1]);
  });
  const double learner_median = core::Median(learner);
  const double hybrid_median = core::Median(hybrid);
  RecordProperty("learner_median", std::to_string(learner_median));
  RecordProperty("hybrid_median", std::to_string(hybrid_median));
  std::cout << GetParam() << ": median episodes to recover, learner "
            << learner_median << ", hybrid " << hybrid_median << "\n";
  EXPECT_LT(hybrid_median, learner_median);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, NavigationOverSeeds,
                         ::testing::Values("frozenlake4x4", "warehouse"),
                         [](const auto& info) {
                           return std::string(info.param);
                         });

}  // namespace
}  // namespace volohm::navigation
