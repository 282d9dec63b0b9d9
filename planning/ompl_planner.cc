#include "planning/ompl_planner.h"

#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include "planning/internal/ompl_search.h"

namespace volohm::planning {

using internal::QuietOmplOnce;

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

  internal::OmplSearch search;
  search.planner = options_.planner;
  search.layout = internal::LayoutOf(options_.space);
  search.bounds_min = options_.bounds_min;
  search.bounds_max = options_.bounds_max;
  search.time_limit = options_.time_limit;
  search.max_iterations = options_.max_iterations;
  search.motion_resolution = options_.motion_resolution;
  search.range = options_.range;
  search.simplify = options_.simplify;
  const internal::OmplFound found = internal::SearchWithOmpl(
      search, core::SplitMix64(options_.seed ^ core::SplitMix64(calls_++)),
      request.start, request.goal,
      [&](const internal::Position& p) {
        return valid({p[0], p[1]});
      },
      t0);
  result.status = found.status;
  result.stats.iterations = found.iterations;
  for (const internal::Position& p : found.path)
    result.path.push_back({p[0], p[1]});
  result.stats.validity_checks = checks;
  return finish();
}

}  // namespace volohm::planning
