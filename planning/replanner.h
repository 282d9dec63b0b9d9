// Path validity and replanning, in the style of MoveIt's and Nav2's plan
// monitors: after each world-model update the remaining path, from the robot's
// position through its next waypoint on, is re-checked, and a new path is
// planned when it became invalid, periodically, or both.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planning/planner.h"
#include "planning/state_validity.h"

namespace volohm::planning {

enum class ReplanTrigger { kOnInvalid, kPeriodic, kBoth };
const char* ReplanTriggerName(ReplanTrigger trigger);  // "invalid", ...
ReplanTrigger ParseReplanTrigger(const std::string& name);

struct ReplannerOptions {
  ReplanTrigger trigger = ReplanTrigger::kOnInvalid;
  double period = 2.0;  // seconds of simulated time between periodic replans
  // A periodic replan replaces a path that is still valid only when it is
  // shorter than what remains of it by this share, in [0, 1): 0 takes every
  // new path (a planner with a random stream would otherwise swap between
  // near-equal paths).
  double keep_margin = 0;
  double check_resolution = 0.05;  // metres between checked points
  void Validate() const;
};

enum class ReplanReason { kInvalidPath, kPeriodic, kGoalMoved };
const char* ReplanReasonName(ReplanReason reason);

struct ReplanRecord {
  double time = 0;  // simulated seconds, of the update that replanned
  ReplanReason reason = ReplanReason::kInvalidPath;
  // The waypoint ending the first invalid motion, when the check failed.
  std::optional<size_t> invalid_waypoint;
  PlanStatus status = PlanStatus::kNoSolution;
  // Wall time from the start of the update (the detection) to the new path:
  // the re-check plus the plan.
  double detect_to_path_ms = 0;
  double length = 0;  // metres, the new path
  // The reference planner's length from the same position (A* on the belief),
  // NaN without a reference or when it found none.
  double reference_length = NAN;
  double length_ratio() const { return length / reference_length; }
  // Whether the new path replaced the old one (a periodic replan's may not:
  // ReplannerOptions::keep_margin).
  bool adopted = true;
};

class Replanner {
 public:
  // Borrows all three, which must outlive it. `reference` may be null.
  Replanner(Planner& planner, const StateValidityChecker& checker,
            const ReplannerOptions& options, Planner* reference = nullptr);

  // Plans from the request's start to its goal at simulated time `time`.
  PlanResult Start(const PlanRequest& request, double time);

  // Call after each world-model update, with the robot at `position` heading
  // for waypoint `next_waypoint` of path(). Re-checks the remaining path and
  // replans from `position` when the trigger says so (a failed replan is
  // retried at the next update). Returns the record unless a periodic
  // replan kept the current path (no shorter by keep_margin, or failed):
  // then the path changed, or a replan of an invalid path or to a moved
  // goal failed. After a taken path the robot heads for its waypoint 1.
  // Every replan is in history().
  std::optional<ReplanRecord> Update(double time,
                                     const Eigen::Vector2d& position,
                                     size_t next_waypoint);

  // The goal moved: the next Update replans to it.
  void MoveGoal(const Eigen::Vector2d& goal);

  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  // Whether the last check found the remaining path valid.
  bool path_valid() const { return path_valid_; }
  const std::vector<ReplanRecord>& history() const { return history_; }
  // Updates whose re-check of the remaining path ran.
  long checks() const { return checks_; }

 private:
  Planner& planner_;
  const StateValidityChecker& checker_;
  ReplannerOptions options_;
  Planner* reference_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> path_;
  bool path_valid_ = false;
  bool goal_moved_ = false;
  double last_plan_time_ = 0;
  long checks_ = 0;
  std::vector<ReplanRecord> history_;
};

}  // namespace volohm::planning
