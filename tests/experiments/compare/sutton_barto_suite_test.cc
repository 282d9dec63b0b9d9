#include "experiments/compare/sutton_barto_suite.h"

#include <gtest/gtest.h>

#include <iostream>

#include "core/rng.h"

namespace volohm::compare {
namespace {

// The book's figure 8.4: after the blocking change Dyna-Q+ finds the new
// route sooner and ends with more reward than Dyna-Q, as a mean over runs.
TEST(SuttonBarto, DynaQPlusOutscoresDynaQInTheBlockingMaze) {
  const learning::SuttonBartoMaze maze = learning::SuttonBartoMazes()[0];
  std::vector<std::string> agents = {"dyna-q", "dyna-q-plus"};
  std::vector<nlohmann::json> lines;
  for (int trial = 0; trial < 20; ++trial) {
    lines.push_back(RunSuttonBarto(
        trial, maze, trial, core::DeriveSeed(7, "test", "", trial), agents));
  }
  const SuttonBartoSummary s = SummarizeSuttonBarto(lines, agents);
  const auto& blocking = s.mazes[0].agents;
  std::cout << "blocking maze, mean cumulative reward at 3000 steps: dyna-q "
            << blocking[0].final_mean << ", dyna-q-plus "
            << blocking[1].final_mean << "\n";
  EXPECT_GT(blocking[1].final_mean, blocking[0].final_mean);
}

}  // namespace
}  // namespace volohm::compare
