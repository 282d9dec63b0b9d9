// The planner interface (house style 2: one call) and its result struct. Not
// finding a path is a status, not an exception.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace volohm::planning {

enum class PlannerKind {
  kAStar,
  kDStarLite,
  kRrtConnect,
  kRrtStar,
  kInformedRrtStar,
  kPrmStar,
  kBitStar
};

// "astar", "dstar", "rrtconnect", "rrtstar", "informedrrtstar", "prmstar",
// "bitstar".
const char* PlannerKindName(PlannerKind kind);
// A* and D* Lite search the grid (planning/grid_planner.h); the others are
// OMPL's (planning/ompl_planner.h).
bool IsGridPlanner(PlannerKind kind);
// Throws InputError naming the value and the known names.
PlannerKind ParsePlannerKind(const std::string& name);
std::vector<std::string> KnownPlannerNames();

enum class PlanStatus {
  kExact,        // a path from start to goal
  kApproximate,  // a path that ends short of the goal (not a solution)
  kNoSolution,   // nothing within the budget
  kInvalidStart,
  kInvalidGoal,
};

// "exact", "approximate", "none", "invalid_start", "invalid_goal".
const char* PlanStatusName(PlanStatus status);

// Points in the plane, metres, world frame.
struct PlanRequest {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

struct PlanStats {
  double plan_ms = 0;   // wall time of the whole call, simplification included
  long iterations = 0;  // planner iterations (A*: nodes expanded)
  long validity_checks = 0;
  // Whether the same seed and budget give the same path, whatever else runs in
  // the process. See OmplPlanner for the planners where it is false.
  bool repeatable = true;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoSolution;
  std::vector<Eigen::Vector2d> path;  // waypoints, start first; empty if none
  double length = 0;                  // metres along `path`
  PlanStats stats;
  bool solved() const { return status == PlanStatus::kExact; }
};

class Planner {
 public:
  virtual ~Planner() = default;
  // Not const: a planner may advance its random stream from call to call.
  virtual PlanResult Plan(const PlanRequest& request) = 0;
};

// Flight: points in space, metres, world frame (mapping/'s, z up).
struct PlanRequest3d {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
};

struct PlanResult3d {
  PlanStatus status = PlanStatus::kNoSolution;
  std::vector<Eigen::Vector3d> path;  // waypoints, start first; empty if none
  double length = 0;                  // metres along `path`
  PlanStats stats;
  bool solved() const { return status == PlanStatus::kExact; }
};

class Planner3d {
 public:
  virtual ~Planner3d() = default;
  virtual PlanResult3d Plan(const PlanRequest3d& request) = 0;
};

// The length of a polyline, metres.
double PathLength(const std::vector<Eigen::Vector2d>& path);
double PathLength(const std::vector<Eigen::Vector3d>& path);

}  // namespace volohm::planning
