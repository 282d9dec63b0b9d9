#include "planning/ompl_planner.h"

#include <ompl/util/RandomNumbers.h>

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

namespace {

internal::OmplSearch SearchOf(const OmplPlannerOptions& options) {
  return internal::SearchOf(options, internal::LayoutOf(options.space));
}

}  // namespace

void OmplPlannerOptions::Validate() const {
  internal::ValidateSearch(SearchOf(*this));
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
  return internal::PlanThroughOmpl<PlanResult, Eigen::Vector2d>(
      SearchOf(options_),
      [&] {
        return core::SplitMix64(options_.seed ^ core::SplitMix64(calls_++));
      },
      request.start, request.goal,
      [&](const Eigen::Vector2d& p) { return checker_.IsValid(p); });
}

}  // namespace volohm::planning
