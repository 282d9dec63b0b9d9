// OMPL sampling-based planners in flight: R3, or R3 x SO2 (a yaw, SE3
// restricted to it), with every state checked by a StateValidityChecker3d (a
// drone's sphere against the octree in FCL, in practice). The same search,
// seeding and budget as the planner in the plane (ompl_planner.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "planning/ompl_planner.h"  // IsRepeatable, SeedOmplProcess
#include "planning/planner.h"
#include "planning/state_validity.h"

namespace volohm::planning {

// R3 x SO2 takes RRTConnect, RRT* and PRM*; InformedRRT* and BIT* search R3
// only (OMPL's informed sampler supports R^n, SE2 and SE3).
enum class FlightSpaceKind { kR3, kR3Yaw };
const char* FlightSpaceKindName(FlightSpaceKind kind);  // "r3", "r3yaw"
FlightSpaceKind ParseFlightSpaceKind(const std::string& name);

struct OmplPlanner3dOptions {
  PlannerKind planner = PlannerKind::kRrtConnect;  // not a grid planner
  FlightSpaceKind space = FlightSpaceKind::kR3;
  // The volume states are sampled from, metres; states outside are invalid.
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Constant(10);
  // As OmplPlannerOptions: an iteration limit that repeats exactly (0: none)
  // and a wall-clock guard, metres between checked states, the extension
  // step (0: OMPL's default), the simplifier, and the seed of every
  // generator (call k of Plan() uses one derived from (seed, k)).
  double time_limit = 1.0;
  long max_iterations = 0;
  double motion_resolution = 0.05;
  double range = 2.0;
  bool simplify = true;
  uint64_t seed = 1;
  void Validate() const;
};

class OmplPlanner3d : public Planner3d {
 public:
  // Borrows `checker`, which must outlive the planner.
  OmplPlanner3d(const StateValidityChecker3d& checker,
                const OmplPlanner3dOptions& options);

  // kInvalidStart/kInvalidGoal when that point is outside the bounds or
  // invalid; otherwise the planner runs within its budget.
  PlanResult3d Plan(const PlanRequest3d& request) override;

  const OmplPlanner3dOptions& options() const { return options_; }

 private:
  const StateValidityChecker3d& checker_;
  OmplPlanner3dOptions options_;
  uint64_t calls_ = 0;
};

}  // namespace volohm::planning
