#include "planning/planner.h"

#include <sstream>

#include "core/check.h"

namespace volohm::planning {
namespace {

constexpr PlannerKind kKinds[] = {
    PlannerKind::kAStar,           PlannerKind::kDStarLite,
    PlannerKind::kRrtConnect,      PlannerKind::kRrtStar,
    PlannerKind::kInformedRrtStar, PlannerKind::kPrmStar,
    PlannerKind::kBitStar};

}  // namespace

const char* PlannerKindName(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kAStar:
      return "astar";
    case PlannerKind::kDStarLite:
      return "dstar";
    case PlannerKind::kRrtConnect:
      return "rrtconnect";
    case PlannerKind::kRrtStar:
      return "rrtstar";
    case PlannerKind::kInformedRrtStar:
      return "informedrrtstar";
    case PlannerKind::kPrmStar:
      return "prmstar";
    case PlannerKind::kBitStar:
      return "bitstar";
  }
  return "?";
}

bool IsGridPlanner(PlannerKind kind) {
  return kind == PlannerKind::kAStar || kind == PlannerKind::kDStarLite;
}

std::vector<std::string> KnownPlannerNames() {
  std::vector<std::string> names;
  for (PlannerKind kind : kKinds) names.push_back(PlannerKindName(kind));
  return names;
}

PlannerKind ParsePlannerKind(const std::string& name) {
  for (PlannerKind kind : kKinds) {
    if (name == PlannerKindName(kind)) return kind;
  }
  std::ostringstream known;
  for (const std::string& n : KnownPlannerNames()) known << " " << n;
  VOLOHM_THROW_UNLESS(false, "unknown planner '"
                                 << name
                                 << "'; expected one of:" << known.str());
  return PlannerKind::kAStar;
}

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExact:
      return "exact";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kNoSolution:
      return "none";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
  }
  return "?";
}

namespace {

template <class Point>
double LengthOf(const std::vector<Point>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i)
    length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  return LengthOf(path);
}

double PathLength(const std::vector<Eigen::Vector3d>& path) {
  return LengthOf(path);
}

}  // namespace volohm::planning
