#include "planning/replanner.h"

#include <chrono>
#include <cmath>

#include "core/check.h"
#include "planning/path_check.h"

namespace volohm::planning {

const char* ReplanTriggerName(ReplanTrigger trigger) {
  switch (trigger) {
    case ReplanTrigger::kOnInvalid:
      return "invalid";
    case ReplanTrigger::kPeriodic:
      return "periodic";
    case ReplanTrigger::kBoth:
      return "both";
  }
  return "?";
}

ReplanTrigger ParseReplanTrigger(const std::string& name) {
  if (name == "invalid") return ReplanTrigger::kOnInvalid;
  if (name == "periodic") return ReplanTrigger::kPeriodic;
  VOLOHM_THROW_UNLESS(name == "both",
                      "unknown replan trigger '"
                          << name << "'; expected invalid, periodic or both");
  return ReplanTrigger::kBoth;
}

const char* ReplanReasonName(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::kInvalidPath:
      return "invalid_path";
    case ReplanReason::kPeriodic:
      return "periodic";
    case ReplanReason::kGoalMoved:
      return "goal_moved";
  }
  return "?";
}

void ReplannerOptions::Validate() const {
  VOLOHM_THROW_UNLESS(period > 0 && std::isfinite(period),
                      "replan period = " << period << " s, expected > 0");
  VOLOHM_THROW_UNLESS(
      keep_margin >= 0 && keep_margin < 1,
      "replan keep margin = " << keep_margin << ", expected a share in [0, 1)");
  VOLOHM_THROW_UNLESS(
      check_resolution > 0 && std::isfinite(check_resolution),
      "path check resolution = " << check_resolution << " m, expected > 0");
}

Replanner::Replanner(Planner& planner, const StateValidityChecker& checker,
                     const ReplannerOptions& options, Planner* reference)
    : planner_(planner),
      checker_(checker),
      options_(options),
      reference_(reference) {
  options_.Validate();
}

PlanResult Replanner::Start(const PlanRequest& request, double time) {
  goal_ = request.goal;
  goal_moved_ = false;
  PlanResult result = planner_.Plan(request);
  path_ = result.solved() ? result.path : std::vector<Eigen::Vector2d>{};
  path_valid_ = result.solved();
  last_plan_time_ = time;
  return result;
}

void Replanner::MoveGoal(const Eigen::Vector2d& goal) {
  goal_ = goal;
  goal_moved_ = true;
}

std::optional<ReplanRecord> Replanner::Update(double time,
                                              const Eigen::Vector2d& position,
                                              size_t next_waypoint) {
  const auto t0 = std::chrono::steady_clock::now();
  ReplanRecord record;
  record.time = time;
  bool replan = false;
  if (goal_moved_) {
    record.reason = ReplanReason::kGoalMoved;
    replan = true;
  } else {
    ++checks_;
    record.invalid_waypoint =
        path_.empty()
            ? std::optional<size_t>(0)
            : FirstInvalidWaypoint(checker_, path_, next_waypoint, position,
                                   options_.check_resolution);
    path_valid_ = !record.invalid_waypoint;
    const bool periodic_due = time - last_plan_time_ >= options_.period;
    const bool on_invalid = options_.trigger != ReplanTrigger::kPeriodic;
    const bool on_period = options_.trigger != ReplanTrigger::kOnInvalid;
    if (on_invalid && !path_valid_) {
      record.reason = ReplanReason::kInvalidPath;
      replan = true;
    } else if (on_period && periodic_due) {
      record.reason = ReplanReason::kPeriodic;
      replan = true;
    }
  }
  if (!replan) return std::nullopt;

  const PlanRequest request{position, goal_};
  const PlanResult result = planner_.Plan(request);
  record.detect_to_path_ms = std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - t0)
                                 .count();
  record.status = result.status;
  record.length = result.length;
  last_plan_time_ = time;
  // A periodic replan of a path that is still valid keeps it unless the new
  // one is shorter by the margin, if there is one (and keeps it when
  // planning failed).
  const bool keep_current =
      record.reason == ReplanReason::kPeriodic && path_valid_;
  record.adopted = result.solved();
  if (record.adopted && keep_current && options_.keep_margin > 0) {
    double remaining = 0;  // what is left of the path, from the robot
    if (next_waypoint < path_.size()) {
      remaining = (path_[next_waypoint] - position).norm();
      for (size_t i = next_waypoint; i + 1 < path_.size(); ++i) {
        remaining += (path_[i + 1] - path_[i]).norm();
      }
    }
    record.adopted = result.length < (1 - options_.keep_margin) * remaining;
  }
  if (record.adopted) {
    path_ = result.path;
    path_valid_ = true;
    goal_moved_ = false;
  }
  if (reference_ != nullptr) {
    const PlanResult reference = reference_->Plan(request);
    if (reference.solved()) record.reference_length = reference.length;
  }
  history_.push_back(record);
  if (!record.adopted && keep_current) return std::nullopt;
  return record;
}

}  // namespace volohm::planning
