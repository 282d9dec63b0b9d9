// The environment contract (tests/learning/environment_contract.h) over the
// subgoal navigation environment, on two built-in worlds.
#include "navigation/builtin_scenarios.h"
#include "navigation/nav_world.h"
#include "navigation/scenario.h"
#include "navigation/subgoal_nav_env.h"
#include "tests/learning/environment_contract.h"

namespace volohm::navigation {
namespace {

using learning::testing::CaseName;
using learning::testing::EnvironmentCase;
using learning::testing::EnvironmentContract;

// The world and the environment on it, kept alive together.
struct WorldAndEnv {
  explicit WorldAndEnv(const NavScenario& scenario)
      : world(scenario, 3), env(world) {}
  NavWorld world;
  SubgoalNavEnv env;
};

EnvironmentCase Builtin(const std::string& name, const std::string& id,
                        int max_steps) {
  NavScenario scenario = BuiltinScenario(id, VOLOHM_SHARED_DATA);
  scenario.max_steps = max_steps;  // short episodes keep the suite quick
  return {name,
          [scenario] {
            const auto both = std::make_shared<WorldAndEnv>(scenario);
            return std::shared_ptr<learning::Environment>(both, &both->env);
          },
          max_steps};
}

INSTANTIATE_TEST_SUITE_P(
    Navigation, EnvironmentContract,
    ::testing::Values(Builtin("LiftedLake4x4", "frozenlake4x4", 30),
                      Builtin("BlockingMaze", "blocking-maze", 30)),
    CaseName);

}  // namespace
}  // namespace volohm::navigation
