#include "planning/ompl_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "core/check.h"
#include "core/rng.h"

namespace volohm::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The seeds of one Plan() call, handed out in the order OMPL creates its
// generators (deterministic within one call).
class SeedStream {
 public:
  explicit SeedStream(uint64_t seed) : state_(seed) {}
  std::uint_fast32_t Next() {
    state_ = core::SplitMix64(state_);
    return static_cast<std::uint_fast32_t>(state_ >> 32);
  }

 private:
  uint64_t state_;
};

// OMPL keeps its generators in protected members `rng_`; these thin subclasses
// reach them to pin the seed (DESIGN.md, "OMPL pitfall").
template <class Sampler>
class SeededSampler : public Sampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : Sampler(space) {
    this->rng_.setLocalSeed(seed);
  }
};

template <class Base>
class SeededPlanner : public Base {
 public:
  SeededPlanner(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : Base(si) {
    this->rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

void QuietOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

Eigen::Vector2d XyOf(const ob::State* state, StateSpaceKind kind) {
  if (kind == StateSpaceKind::kSE2) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return {s->getX(), s->getY()};
  }
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

void SetXy(ob::State* state, StateSpaceKind kind, const Eigen::Vector2d& xy,
           double yaw) {
  if (kind == StateSpaceKind::kSE2) {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(xy.x(), xy.y());
    s->setYaw(yaw);
    return;
  }
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  s->values[0] = xy.x();
  s->values[1] = xy.y();
}

// The plane, with samplers that draw from `seeds`.
ob::StateSpacePtr MakeSpace(const OmplPlannerOptions& options,
                            const std::shared_ptr<SeedStream>& seeds) {
  ob::RealVectorBounds bounds(2);
  for (int i = 0; i < 2; ++i) {
    bounds.setLow(i, options.bounds_min[i]);
    bounds.setHigh(i, options.bounds_max[i]);
  }
  auto seeded_r2 = [seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler<ob::RealVectorStateSampler>>(
        s, seeds->Next());
  };
  if (options.space == StateSpaceKind::kR2) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(bounds);
    space->setStateSamplerAllocator(seeded_r2);
    return space;
  }
  auto space = std::make_shared<ob::SE2StateSpace>();
  space->setBounds(bounds);
  space->getSubspace(0)->setStateSamplerAllocator(seeded_r2);
  space->getSubspace(1)->setStateSamplerAllocator(
      [seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<SeededSampler<ob::SO2StateSampler>>(
            s, seeds->Next());
      });
  return space;
}

ob::PlannerPtr MakePlanner(PlannerKind kind, const ob::SpaceInformationPtr& si,
                           SeedStream& seeds, double range) {
  switch (kind) {
    case PlannerKind::kRrtConnect: {
      auto p = std::make_shared<SeededPlanner<og::RRTConnect>>(si, seeds.Next());
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerKind::kRrtStar: {
      auto p = std::make_shared<SeededPlanner<og::RRTstar>>(si, seeds.Next());
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerKind::kInformedRrtStar: {
      auto p =
          std::make_shared<SeededPlanner<og::InformedRRTstar>>(si, seeds.Next());
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerKind::kPrmStar:
      return std::make_shared<SeededPlanner<og::PRMstar>>(si, seeds.Next());
    case PlannerKind::kBitStar:
      return std::make_shared<og::BITstar>(si);
    case PlannerKind::kAStar:
      break;
  }
  VOLOHM_DEMAND(false);
  return nullptr;
}

// See the class comment.
bool IsRepeatable(PlannerKind kind) {
  return kind == PlannerKind::kRrtConnect || kind == PlannerKind::kRrtStar;
}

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
  VOLOHM_THROW_UNLESS(planner != PlannerKind::kAStar,
                      "planner = astar is not an OMPL planner");
  VOLOHM_THROW_UNLESS(bounds_min.allFinite() && bounds_max.allFinite() &&
                          (bounds_max.array() > bounds_min.array()).all(),
                      "planner bounds [" << bounds_min.transpose() << "] to ["
                                         << bounds_max.transpose()
                                         << "], expected min < max");
  VOLOHM_THROW_UNLESS(time_limit > 0, "time limit = " << time_limit
                                                      << " s, expected > 0");
  VOLOHM_THROW_UNLESS(max_iterations >= 0,
                      "iteration limit = " << max_iterations
                                           << ", expected >= 0 (0: none)");
  VOLOHM_THROW_UNLESS(
      motion_resolution > 0 && std::isfinite(motion_resolution),
      "motion resolution = " << motion_resolution << " m, expected > 0");
  VOLOHM_THROW_UNLESS(range >= 0 && std::isfinite(range),
                      "planner range = " << range
                                         << " m, expected >= 0 (0: default)");
}

void SeedOmplProcess(uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    QuietOmplOnce();
    // OMPL refuses a zero seed.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 0xfffffffbULL) + 1);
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
  auto inside = [&](const Eigen::Vector2d& p) {
    return (p.array() >= options_.bounds_min.array()).all() &&
           (p.array() <= options_.bounds_max.array()).all();
  };
  auto valid = [&](const Eigen::Vector2d& p) {
    ++checks;
    return inside(p) && checker_.IsValid(p);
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

  const Eigen::Vector2d heading = request.goal - request.start;
  const double yaw = std::atan2(heading.y(), heading.x());
  ob::ScopedState<> start(space), goal(space);
  SetXy(start.get(), kind, request.start, yaw);
  SetXy(goal.get(), kind, request.goal, yaw);
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start, goal, 1e-9);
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
  result.stats.iterations =
      options_.max_iterations > 0 ? std::min(iterations, options_.max_iterations)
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
