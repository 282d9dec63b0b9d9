// Runs a built-in scenario's planner through the installed library and
// prints how it recovered: the smallest program that uses volohm.
#include <iostream>

#include "core/data_dir.h"
#include "navigation/builtin_scenarios.h"
#include "navigation/run_navigation.h"

int main() {
  using namespace volohm;
  navigation::NavOptions options;
  options.scenario =
      navigation::BuiltinScenario("warehouse", core::DefaultDataDir());
  options.controllers = navigation::ParseNavControllers("planner");
  const navigation::NavResult result = navigation::RunNavigation(options);
  for (const navigation::NavControllerResult& c : result.controllers) {
    std::cout << c.controller.name << ": "
              << (c.recovered ? "recovered" : "did not recover") << "\n";
  }
  return result.controllers.empty() ? 1 : 0;
}
