#include "planning/internal/ompl_search.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace volohm::planning::internal {
namespace {

// Vertex reduction and shortcutting over the whole path, repeated until two
// rounds in a row shorten it by less than a millimetre. Deterministic for a
// seeded simplifier (no time limit inside).
void Simplify(og::PathSimplifier& simplifier, og::PathGeometric& path) {
  constexpr double kWholePath = 1.0;  // shortcuts may span the whole path
  double length = path.length();
  int idle_rounds = 0;
  for (int round = 0; round < 50 && idle_rounds < 2; ++round) {
    simplifier.reduceVertices(path, 0, 0, kWholePath);
    simplifier.shortcutPath(path, 0, 0, kWholePath);
    simplifier.collapseCloseVertices(path);
    const double shorter = path.length();
    idle_rounds = shorter > length - 1e-3 ? idle_rounds + 1 : 0;
    length = shorter;
  }
}

}  // namespace

void ValidateSearch(const OmplSearch& search) {
  VOLOHM_THROW_UNLESS(!IsGridPlanner(search.planner),
                      "planner = " << PlannerKindName(search.planner)
                                   << " is not an OMPL planner");
  const Position& lo = search.bounds_min;
  const Position& hi = search.bounds_max;
  VOLOHM_THROW_UNLESS(
      lo.allFinite() && hi.allFinite() && (hi.array() > lo.array()).all(),
      "planner bounds [" << lo.transpose() << "] to [" << hi.transpose()
                         << "], expected min < max");
  VOLOHM_THROW_UNLESS(
      search.time_limit > 0,
      "time limit = " << search.time_limit << " s, expected > 0");
  VOLOHM_THROW_UNLESS(search.max_iterations >= 0,
                      "iteration limit = " << search.max_iterations
                                           << ", expected >= 0 (0: none)");
  VOLOHM_THROW_UNLESS(
      search.motion_resolution > 0 && std::isfinite(search.motion_resolution),
      "motion resolution = " << search.motion_resolution << " m, expected > 0");
  // OMPL takes it as a fraction of the space's extent, at most 1.
  const double diagonal = (hi - lo).norm();
  VOLOHM_THROW_UNLESS(
      search.motion_resolution <= diagonal,
      "motion resolution = " << search.motion_resolution
                             << " m is longer than the map's diagonal ("
                             << diagonal << " m); expected a shorter step");
  VOLOHM_THROW_UNLESS(
      search.range >= 0 && std::isfinite(search.range),
      "planner range = " << search.range << " m, expected >= 0 (0: default)");
}

OmplFound SearchWithOmpl(const OmplSearch& search, uint64_t seed,
                         const Position& start, const Position& goal,
                         const std::function<bool(const Position&)>& valid,
                         std::chrono::steady_clock::time_point start_time) {
  auto seeds = std::make_shared<SeedStream>(seed);
  const SpaceLayout layout = search.layout;
  ob::StateSpacePtr space =
      MakeSpace(layout, search.bounds_min, search.bounds_max, seeds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&](const ob::State* s) { return valid(PositionOf(s, layout)); });
  si->setStateValidityCheckingResolution(search.motion_resolution /
                                         space->getMaximumExtent());
  si->setup();

  const StartGoal states = StatesOf(space, layout, start, goal);
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(states.start, states.goal, kGoalThreshold);
  problem->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(si));

  ob::PlannerPtr planner =
      MakePlanner(search.planner, si, *seeds, search.range);
  planner->setProblemDefinition(problem);
  planner->setup();

  // Iterations are the termination checks of the planning thread (PRM checks
  // for a solution from a second thread, which is not counted).
  const std::thread::id planning_thread = std::this_thread::get_id();
  const auto deadline =
      start_time +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(search.time_limit));
  long iterations = 0;
  std::atomic<bool> out_of_iterations{false};
  ob::PlannerTerminationCondition budget([&] {
    if (std::this_thread::get_id() == planning_thread) {
      ++iterations;
      if (search.max_iterations > 0 && iterations > search.max_iterations) {
        out_of_iterations = true;
      }
    }
    return out_of_iterations || std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = planner->solve(budget);
  OmplFound found;
  found.iterations = search.max_iterations > 0
                         ? std::min(iterations, search.max_iterations)
                         : iterations;
  if (status == ob::PlannerStatus::EXACT_SOLUTION ||
      status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (exact && search.simplify) {
      SeededSimplifier simplifier(si, seeds->Next());
      Simplify(simplifier, path);
    }
    found.path.reserve(path.getStateCount());
    for (size_t i = 0; i < path.getStateCount(); ++i) {
      found.path.push_back(PositionOf(path.getState(i), layout));
    }
    found.status = exact ? PlanStatus::kExact : PlanStatus::kApproximate;
  }
  return found;
}

}  // namespace volohm::planning::internal
