#include "planning/ompl_benchmark.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/check.h"
#include "planning/internal/ompl_setup.h"

namespace volohm::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void OmplBenchmarkOptions::Validate() const {
  VOLOHM_THROW_UNLESS(runs >= 1,
                      "benchmark runs = " << runs << ", expected >= 1");
}

void RunOmplBenchmark(const StateValidityChecker& checker,
                      const OmplPlannerOptions& base,
                      const std::vector<PlannerKind>& planners,
                      const PlanRequest& request,
                      const OmplBenchmarkOptions& options,
                      const std::string& log_path) {
  base.Validate();
  options.Validate();
  VOLOHM_THROW_UNLESS(!planners.empty(), "benchmark: no planner chosen");
  for (PlannerKind kind : planners) {
    VOLOHM_THROW_UNLESS(!IsGridPlanner(kind),
                        "benchmark: " << PlannerKindName(kind)
                                      << " is not an OMPL planner; choose "
                                         "among the OMPL planners");
  }
  internal::QuietOmplOnce();
  auto seeds = std::make_shared<internal::SeedStream>(base.seed);
  const StateSpaceKind kind = base.space;
  og::SimpleSetup setup(internal::MakeSpace(base, seeds));
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  setup.setStateValidityChecker([&](const ob::State* s) {
    const Eigen::Vector2d p = internal::XyOf(s, kind);
    return internal::InsideBounds(base, p) && checker.IsValid(p);
  });
  si->setStateValidityCheckingResolution(
      base.motion_resolution / si->getStateSpace()->getMaximumExtent());
  const internal::StartGoal states =
      internal::StatesOf(si->getStateSpace(), kind, request);
  setup.setStartAndGoalStates(states.start, states.goal,
                              internal::kGoalThreshold);
  setup.setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(si));
  setup.setup();

  ompl::tools::Benchmark benchmark(setup, options.experiment);
  for (PlannerKind planner : planners) {
    benchmark.addPlanner(
        internal::MakePlanner(planner, si, *seeds, base.range));
  }
  ompl::tools::Benchmark::Request run;
  run.maxTime = base.time_limit;
  run.runCount = static_cast<unsigned int>(options.runs);
  run.displayProgress = options.display_progress;
  run.saveConsoleOutput = false;
  run.simplify = base.simplify;
  benchmark.benchmark(run);
  // In memory, then through the one checked writer: OMPL's own file writer
  // ignores a full disk.
  std::ostringstream log;
  if (!benchmark.saveResultsToStream(log)) {
    throw std::runtime_error(log_path + ": OMPL could not format the log");
  }
  core::WriteFileAtomically(log_path, log.str());
}

}  // namespace volohm::planning
