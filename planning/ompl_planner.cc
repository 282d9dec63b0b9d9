#include "planning/ompl_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "planning/internal/ompl_setup.h"

namespace volohm::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using internal::MakePlanner;
using internal::MakeSpace;
using internal::QuietOmplOnce;
using internal::SeededSimplifier;
using internal::SeedStream;
using internal::XyOf;

std::vector<Eigen::Vector2d> Waypoints(const og::PathGeometric& path,
                                       StateSpaceKind kind) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(path.getStateCount());
  for (size_t i = 0; i < path.getStateCount(); ++i) {
    points.push_back(XyOf(path.getState(i), kind));
  }
  return points;
}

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

const char* StateSpaceKindName(StateSpaceKind kind) {
  return kind == StateSpaceKind::kSE2 ? "se2" : "r2";
}

StateSpaceKind ParseStateSpaceKind(const std::string& name) {
  if (name == "r2") return StateSpaceKind::kR2;
  VOLOHM_THROW_UNLESS(name == "se2", "unknown state space '"
                                         << name << "'; expected r2 or se2");
  return StateSpaceKind::kSE2;
}

void OmplPlannerOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      !IsGridPlanner(planner),
      "planner = " << PlannerKindName(planner) << " is not an OMPL planner");
  VOLOHM_THROW_UNLESS(bounds_min.allFinite() && bounds_max.allFinite() &&
                          (bounds_max.array() > bounds_min.array()).all(),
                      "planner bounds [" << bounds_min.transpose() << "] to ["
                                         << bounds_max.transpose()
                                         << "], expected min < max");
  VOLOHM_THROW_UNLESS(time_limit > 0,
                      "time limit = " << time_limit << " s, expected > 0");
  VOLOHM_THROW_UNLESS(
      max_iterations >= 0,
      "iteration limit = " << max_iterations << ", expected >= 0 (0: none)");
  VOLOHM_THROW_UNLESS(
      motion_resolution > 0 && std::isfinite(motion_resolution),
      "motion resolution = " << motion_resolution << " m, expected > 0");
  // OMPL takes it as a fraction of the space's extent, at most 1.
  const double diagonal = (bounds_max - bounds_min).norm();
  VOLOHM_THROW_UNLESS(
      motion_resolution <= diagonal,
      "motion resolution = " << motion_resolution
                             << " m is longer than the map's diagonal ("
                             << diagonal << " m); expected a shorter step");
  VOLOHM_THROW_UNLESS(
      range >= 0 && std::isfinite(range),
      "planner range = " << range << " m, expected >= 0 (0: default)");
}

bool IsRepeatable(PlannerKind kind) {
  return kind == PlannerKind::kRrtConnect || kind == PlannerKind::kRrtStar;
}

void SeedOmplProcess(uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    QuietOmplOnce();
    // OMPL refuses a zero seed.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 0xfffffffbULL) +
                       1);
  });
}

OmplPlanner::OmplPlanner(const StateValidityChecker& checker,
                         const OmplPlannerOptions& options)
    : checker_(checker), options_(options) {
  options_.Validate();
  QuietOmplOnce();
}

OmplPlanner::~OmplPlanner() = default;

PlanResult OmplPlanner::Plan(const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  result.stats.repeatable = IsRepeatable(options_.planner);
  auto finish = [&] {
    result.length = PathLength(result.path);
    result.stats.plan_ms = std::chrono::duration<double, std::milli>(
                               std::chrono::steady_clock::now() - t0)
                               .count();
    return result;
  };
  std::atomic<long> checks{0};
  auto valid = [&](const Eigen::Vector2d& p) {
    ++checks;
    return internal::InsideBounds(options_, p) && checker_.IsValid(p);
  };
  if (!valid(request.start)) {
    result.status = PlanStatus::kInvalidStart;
    result.stats.validity_checks = checks;
    return finish();
  }
  if (!valid(request.goal)) {
    result.status = PlanStatus::kInvalidGoal;
    result.stats.validity_checks = checks;
    return finish();
  }

  auto seeds = std::make_shared<SeedStream>(
      core::SplitMix64(options_.seed ^ core::SplitMix64(calls_++)));
  const StateSpaceKind kind = options_.space;
  ob::StateSpacePtr space = MakeSpace(options_, seeds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&](const ob::State* s) { return valid(XyOf(s, kind)); });
  si->setStateValidityCheckingResolution(options_.motion_resolution /
                                         space->getMaximumExtent());
  si->setup();

  const internal::StartGoal states = internal::StatesOf(space, kind, request);
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(states.start, states.goal,
                                 internal::kGoalThreshold);
  problem->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(si));

  ob::PlannerPtr planner =
      MakePlanner(options_.planner, si, *seeds, options_.range);
  planner->setProblemDefinition(problem);
  planner->setup();

  // Iterations are the termination checks of the planning thread (PRM checks
  // for a solution from a second thread, which is not counted).
  const std::thread::id planning_thread = std::this_thread::get_id();
  const auto deadline =
      t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
               std::chrono::duration<double>(options_.time_limit));
  long iterations = 0;
  std::atomic<bool> out_of_iterations{false};
  ob::PlannerTerminationCondition budget([&] {
    if (std::this_thread::get_id() == planning_thread) {
      ++iterations;
      if (options_.max_iterations > 0 && iterations > options_.max_iterations) {
        out_of_iterations = true;
      }
    }
    return out_of_iterations || std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = planner->solve(budget);
  result.stats.iterations = options_.max_iterations > 0
                                ? std::min(iterations, options_.max_iterations)
                                : iterations;
  if (status == ob::PlannerStatus::EXACT_SOLUTION ||
      status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (exact && options_.simplify) {
      SeededSimplifier simplifier(si, seeds->Next());
      Simplify(simplifier, path);
    }
    result.path = Waypoints(path, kind);
    result.status = exact ? PlanStatus::kExact : PlanStatus::kApproximate;
  }
  result.stats.validity_checks = checks;
  return finish();
}

}  // namespace volohm::planning
