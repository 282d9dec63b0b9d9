#include "planning/ompl_planner_3d.h"

#include "core/check.h"
#include "core/rng.h"
#include "planning/internal/ompl_search.h"

namespace volohm::planning {
namespace {

internal::OmplSearch SearchOf(const OmplPlanner3dOptions& options) {
  return internal::SearchOf(options,
                            {3, options.space == FlightSpaceKind::kR3Yaw});
}

}  // namespace

const char* FlightSpaceKindName(FlightSpaceKind kind) {
  return kind == FlightSpaceKind::kR3Yaw ? "r3yaw" : "r3";
}

FlightSpaceKind ParseFlightSpaceKind(const std::string& name) {
  if (name == "r3") return FlightSpaceKind::kR3;
  VOLOHM_THROW_UNLESS(name == "r3yaw", "unknown flight space '"
                                           << name
                                           << "'; expected r3 or r3yaw");
  return FlightSpaceKind::kR3Yaw;
}

void OmplPlanner3dOptions::Validate() const {
  internal::ValidateSearch(SearchOf(*this));
  VOLOHM_THROW_UNLESS(
      space == FlightSpaceKind::kR3 ||
          (planner != PlannerKind::kInformedRrtStar &&
           planner != PlannerKind::kBitStar),
      "planner = " << PlannerKindName(planner)
                   << " cannot search r3yaw (OMPL's informed sampler knows "
                      "R^n, SE2 and SE3 only); expected space r3, or "
                      "rrtconnect, rrtstar or prmstar");
}

OmplPlanner3d::OmplPlanner3d(const StateValidityChecker3d& checker,
                             const OmplPlanner3dOptions& options)
    : checker_(checker), options_(options) {
  options_.Validate();
  internal::QuietOmplOnce();
}

PlanResult3d OmplPlanner3d::Plan(const PlanRequest3d& request) {
  return internal::PlanThroughOmpl<PlanResult3d, Eigen::Vector3d>(
      SearchOf(options_),
      [&] {
        return core::SplitMix64(options_.seed ^ core::SplitMix64(calls_++));
      },
      request.start, request.goal,
      [&](const Eigen::Vector3d& p) { return checker_.IsValid(p); });
}

}  // namespace volohm::planning
