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

// A point of the space a planner searches: x, y (and z in flight), metres;
// storage for three, so that a state check allocates nothing.
using Position = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

// The state spaces: the plane (R2, or SE2 with a heading) and flight (R3, or
// R3 x SO2 with a yaw). Headings and yaws do not matter to the round robots
// here; they only shape the space the planner samples.
struct SpaceLayout {
  int dims = 2;      // 2 or 3
  bool yaw = false;  // with a heading (SE2) or a yaw (R3 x SO2)
};

inline SpaceLayout LayoutOf(StateSpaceKind kind) {
  return {2, kind == StateSpaceKind::kSE2};
}

inline Position PositionOf(const ob::State* state, SpaceLayout layout) {
  Position p(layout.dims);
  if (layout.dims == 2 && layout.yaw) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    p << s->getX(), s->getY();
    return p;
  }
  const ob::State* position =
      layout.yaw ? state->as<ob::CompoundState>()->components[0] : state;
  const auto* values = position->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < layout.dims; ++i) p[i] = values->values[i];
  return p;
}

inline void SetPosition(ob::State* state, SpaceLayout layout, const Position& p,
                        double yaw) {
  if (layout.dims == 2 && layout.yaw) {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(p[0], p[1]);
    s->setYaw(yaw);
    return;
  }
  ob::State* position = state;
  if (layout.yaw) {
    auto* compound = state->as<ob::CompoundState>();
    position = compound->components[0];
    compound->components[1]->as<ob::SO2StateSpace::StateType>()->value = yaw;
  }
  auto* values = position->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < layout.dims; ++i) values->values[i] = p[i];
}

inline Eigen::Vector2d XyOf(const ob::State* state, StateSpaceKind kind) {
  const Position p = PositionOf(state, LayoutOf(kind));
  return {p[0], p[1]};
}

// The space over the box [lo, hi], with samplers that draw from `seeds`.
inline ob::StateSpacePtr MakeSpace(SpaceLayout layout, const Position& lo,
                                   const Position& hi,
                                   const std::shared_ptr<SeedStream>& seeds) {
  ob::RealVectorBounds bounds(layout.dims);
  for (int i = 0; i < layout.dims; ++i) {
    bounds.setLow(i, lo[i]);
    bounds.setHigh(i, hi[i]);
  }
  auto seeded_rn = [seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler<ob::RealVectorStateSampler>>(
        s, seeds->Next());
  };
  auto seeded_so2 = [seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler<ob::SO2StateSampler>>(s,
                                                                seeds->Next());
  };
  if (!layout.yaw) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(layout.dims);
    space->setBounds(bounds);
    space->setStateSamplerAllocator(seeded_rn);
    return space;
  }
  if (layout.dims == 2) {
    auto space = std::make_shared<ob::SE2StateSpace>();
    space->setBounds(bounds);
    space->getSubspace(0)->setStateSamplerAllocator(seeded_rn);
    space->getSubspace(1)->setStateSamplerAllocator(seeded_so2);
    return space;
  }
  // R3 x SO2, weighted as SE2 weighs its heading.
  auto position = std::make_shared<ob::RealVectorStateSpace>(3);
  position->setBounds(bounds);
  position->setStateSamplerAllocator(seeded_rn);
  auto yaw = std::make_shared<ob::SO2StateSpace>();
  yaw->setStateSamplerAllocator(seeded_so2);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(position, 1.0);
  space->addSubspace(yaw, 0.5);
  space->lock();
  return space;
}

inline ob::StateSpacePtr MakeSpace(const OmplPlannerOptions& options,
                                   const std::shared_ptr<SeedStream>& seeds) {
  return MakeSpace(LayoutOf(options.space), options.bounds_min,
                   options.bounds_max, seeds);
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

// Whether `p` lies in the box [lo, hi] the planner samples (faces included).
template <class Point>
bool InsideBox(const Position& lo, const Position& hi, const Point& p) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

inline bool InsideBounds(const OmplPlannerOptions& options,
                         const Eigen::Vector2d& p) {
  return InsideBox(options.bounds_min, options.bounds_max, p);
}

// Start and goal as OMPL states; with a heading or yaw, both face from start
// to goal in the plane (the robots are round: it does not matter).
struct StartGoal {
  ob::ScopedState<> start;
  ob::ScopedState<> goal;
};

inline StartGoal StatesOf(const ob::StateSpacePtr& space, SpaceLayout layout,
                          const Position& start, const Position& goal) {
  const double yaw = std::atan2(goal[1] - start[1], goal[0] - start[0]);
  StartGoal states{ob::ScopedState<>(space), ob::ScopedState<>(space)};
  SetPosition(states.start.get(), layout, start, yaw);
  SetPosition(states.goal.get(), layout, goal, yaw);
  return states;
}

inline StartGoal StatesOf(const ob::StateSpacePtr& space, StateSpaceKind kind,
                          const PlanRequest& request) {
  return StatesOf(space, LayoutOf(kind), request.start, request.goal);
}

// The distance within which a state counts as the goal, in OMPL units.
constexpr double kGoalThreshold = 1e-9;

}  // namespace volohm::planning::internal
