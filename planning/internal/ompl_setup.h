// OMPL set-up shared by the planner and the benchmark: seeded samplers,
// planners and simplifier, state conversion. Internal to planning/: included
// from .cc files only, so that OMPL stays out of the public headers.
#pragma once

#include <ompl/base/SpaceInformation.h>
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

#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "core/check.h"
#include "core/rng.h"
#include "planning/ompl_planner.h"

namespace volohm::planning::internal {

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

inline void QuietOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
}

inline Eigen::Vector2d XyOf(const ob::State* state, StateSpaceKind kind) {
  if (kind == StateSpaceKind::kSE2) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return {s->getX(), s->getY()};
  }
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

inline void SetXy(ob::State* state, StateSpaceKind kind,
                  const Eigen::Vector2d& xy, double yaw) {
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
inline ob::StateSpacePtr MakeSpace(const OmplPlannerOptions& options,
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

inline ob::PlannerPtr MakePlanner(PlannerKind kind,
                                  const ob::SpaceInformationPtr& si,
                                  SeedStream& seeds, double range) {
  switch (kind) {
    case PlannerKind::kRrtConnect: {
      auto p =
          std::make_shared<SeededPlanner<og::RRTConnect>>(si, seeds.Next());
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerKind::kRrtStar: {
      auto p = std::make_shared<SeededPlanner<og::RRTstar>>(si, seeds.Next());
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerKind::kInformedRrtStar: {
      auto p = std::make_shared<SeededPlanner<og::InformedRRTstar>>(
          si, seeds.Next());
      if (range > 0) p->setRange(range);
      return p;
    }
    case PlannerKind::kPrmStar:
      return std::make_shared<SeededPlanner<og::PRMstar>>(si, seeds.Next());
    case PlannerKind::kBitStar:
      return std::make_shared<og::BITstar>(si);
    case PlannerKind::kAStar:
    case PlannerKind::kDStarLite:
      break;
  }
  VOLOHM_DEMAND(false);
  return nullptr;
}

inline bool InsideBounds(const OmplPlannerOptions& options,
                         const Eigen::Vector2d& p) {
  return (p.array() >= options.bounds_min.array()).all() &&
         (p.array() <= options.bounds_max.array()).all();
}

// The request's start and goal as OMPL states; in SE2 both face from start to
// goal (the robot is a cylinder: its heading does not matter).
struct StartGoal {
  ob::ScopedState<> start;
  ob::ScopedState<> goal;
};

inline StartGoal StatesOf(const ob::StateSpacePtr& space, StateSpaceKind kind,
                          const PlanRequest& request) {
  const Eigen::Vector2d heading = request.goal - request.start;
  const double yaw = std::atan2(heading.y(), heading.x());
  StartGoal states{ob::ScopedState<>(space), ob::ScopedState<>(space)};
  SetXy(states.start.get(), kind, request.start, yaw);
  SetXy(states.goal.get(), kind, request.goal, yaw);
  return states;
}

// The distance within which a state counts as the goal, in OMPL units.
constexpr double kGoalThreshold = 1e-9;

}  // namespace volohm::planning::internal
