#include "navigation/run_navigation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <set>

#include "navigation/builtin_scenarios.h"
#include "planning/path_check.h"

namespace volohm::navigation {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kData = VOLOHM_SHARED_DATA;

NavResult Navigate(const std::string& scenario, const std::string& controllers,
                   uint64_t seed, int episodes = 0) {
  NavOptions options;
  options.scenario = BuiltinScenario(scenario, kData);
  options.controllers = ParseNavControllers(controllers);
  options.seed = seed;
  options.episodes = episodes;
  return RunNavigation(options);
}

// Whether every segment of `path` is clear of the ground truth's obstacles,
// checked every centimetre.
bool ClearOnTruth(const std::vector<Eigen::Vector2d>& path,
                  const NavScenario& s, bool events_applied) {
  NavWorld world(s, 0);
  if (events_applied) world.ApplyEvents();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    if (!planning::IsMotionValid(world.truth_checker(), path[i], path[i + 1],
                                 0.01)) {
      return false;
    }
  }
  return true;
}

TEST(ParseNavControllers, NamesRulesAndRejectsUnknowns) {
  const auto c = ParseNavControllers("planner,learner:vdbe,hybrid");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].kind, NavControllerKind::kPlanner);
  EXPECT_EQ(c[1].rule, "vdbe");
  EXPECT_EQ(c[1].name, "learner:vdbe");
  EXPECT_EQ(c[2].rule, "volitional");
  EXPECT_THAT(
      [] { ParseNavControllers("oracle"); },
      ThrowsMessage<core::InputError>(HasSubstr(
          "unknown controller 'oracle'; expected planner[:PLANNER], dstar, "
          "learner[:RULE]")));
  EXPECT_THAT(
      [] { ParseNavControllers("learner:greedy"); },
      ThrowsMessage<core::InputError>(HasSubstr("unknown rule 'greedy'")));
}

TEST(ParseNavControllers, NamesThePlannerOfAPlannerController) {
  const auto c = ParseNavControllers("planner,dstar,planner:bitstar");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].planner, planning::PlannerKind::kRrtConnect);
  EXPECT_EQ(c[1].kind, NavControllerKind::kPlanner);
  EXPECT_EQ(c[1].planner, planning::PlannerKind::kDStarLite);
  EXPECT_FALSE(c[1].learns());
  EXPECT_EQ(c[2].planner, planning::PlannerKind::kBitStar);
  EXPECT_EQ(c[2].name, "planner:bitstar");
  EXPECT_THAT([] { ParseNavControllers("dstar,planner:dstar"); },
              ThrowsMessage<core::InputError>(HasSubstr("listed twice")));
  EXPECT_THAT([] { ParseNavControllers("planner:rrt"); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "controller 'planner:rrt': unknown planner 'rrt'")));
}

// One vocabulary in navigate and compare: a rule alone names a learner (as
// compare's suites list them), and one controller twice is refused.
TEST(ParseNavControllers, TakesARuleAloneAsALearner) {
  const auto c = ParseNavControllers("planner,hybrid,fixed,learner:vdbe");
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[1].kind, NavControllerKind::kHybrid);
  EXPECT_EQ(c[1].rule, "volitional");
  EXPECT_EQ(c[2].kind, NavControllerKind::kLearner);
  EXPECT_EQ(c[2].rule, "fixed");
  EXPECT_EQ(c[2].name, "fixed");
  EXPECT_EQ(c[3].name, "learner:vdbe");
  EXPECT_THAT([] { ParseNavControllers("fixed,fixed"); },
              ThrowsMessage<core::InputError>(HasSubstr("listed twice")));
  EXPECT_THAT([] { ParseNavControllers("learner,volitional"); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "controllers 'learner' and 'volitional' are the same "
                  "controller, listed twice")));
}

// The lifted lake: the pillar on state 9 is found by the robots' scans, and
// all three controllers recover.
TEST(RunNavigation, FrozenLake4x4EventsAreDetectedFromScansAndAllRecover) {
  const NavResult r = Navigate("frozenlake4x4", "planner,learner,hybrid", 3);
  EXPECT_DOUBLE_EQ(r.optimal_before, 6.0);
  EXPECT_DOUBLE_EQ(r.optimal_after, 6.0);  // routes avoiding 9 remain
  for (const NavControllerResult& c : r.controllers) {
    SCOPED_TRACE(c.controller.name);
    EXPECT_TRUE(c.recovered);
    EXPECT_TRUE(c.mastered);
    for (const NavEventRecord& e : c.events) {
      if (e.type == "false_alarm") continue;
      EXPECT_EQ(e.type, "block");
      EXPECT_EQ(e.source, "map");
      // Never from the schedule: a detection comes after the change, from a
      // later scan.
      EXPECT_GT(e.latency, 0);
      EXPECT_GE(e.detected_time, e.true_time);
    }
  }
  const NavControllerResult& learner = r.controllers[1];
  EXPECT_GT(learner.pre_episodes, 0);
  EXPECT_GT(learner.recovery_episodes, 0);
  EXPECT_DOUBLE_EQ(learner.path_length, 6.0);
  EXPECT_FALSE(learner.episodes.empty());
}

// The warehouse's pallet cuts the central aisle: the planner sees it, replans
// around the shelves, and its new path is clear on the ground truth.
TEST(RunNavigation, WarehousePlannerReplansAroundThePalletOnAValidPath) {
  const NavResult r = Navigate("warehouse", "planner", 3);
  EXPECT_DOUBLE_EQ(r.optimal_before, 13.0);
  EXPECT_DOUBLE_EQ(r.optimal_after, 19.0);
  const NavControllerResult& planner = r.controllers[0];
  ASSERT_TRUE(planner.recovered);
  EXPECT_GT(planner.recovery_time, 0);
  EXPECT_GE(planner.replans, 1);
  EXPECT_EQ(planner.collisions, 0);
  bool detected = false;
  for (const NavEventRecord& e : planner.events) detected |= e.type == "block";
  EXPECT_TRUE(detected);
  EXPECT_TRUE(ClearOnTruth(planner.route_after,
                           BuiltinScenario("warehouse", kData), true));
  EXPECT_FALSE(ClearOnTruth(planner.route_before,
                            BuiltinScenario("warehouse", kData), true));
  // Around the shelves from where it stood, near the octile optimum. That
  // optimum runs from the centre of the robot's cell (up to half a cell
  // diagonal away), and an any-angle path is up to 8% shorter than an octile
  // one (1.0824 at 22.5 degrees).
  const double half_diagonal = 0.5 * std::sqrt(2.0);
  EXPECT_GT(planner.path_length,
            (planner.optimal_length - half_diagonal) / 1.0824);
  EXPECT_LT(planner.path_length, 1.25 * planner.optimal_length);
}

// The blocking maze closes the gap the route used and opens one at the other
// end of the wall, which the belief holds clamped occupied: it shows no route
// at all. Nav2's answer, the recovery behaviours (forget part of the belief,
// look again), finds the new gap; without them neither planner recovers.
TEST(RunNavigation, PlannersRecoverInTheBlockingMazeThroughRecoveryBehaviours) {
  for (const int tries : {0, 6}) {
    SCOPED_TRACE("tries " + std::to_string(tries));
    NavOptions options;
    options.scenario = BuiltinScenario("blocking-maze", kData);
    options.controllers = ParseNavControllers("planner,dstar");
    options.planner_recovery.tries = tries;
    const NavResult r = RunNavigation(options);
    for (const NavControllerResult& c : r.controllers) {
      SCOPED_TRACE(c.controller.name);
      EXPECT_EQ(c.recovered, tries > 0);
      EXPECT_EQ(c.collisions, 0);
      if (tries == 0) {
        EXPECT_TRUE(c.recoveries.empty());
        continue;
      }
      ASSERT_FALSE(c.recoveries.empty());
      EXPECT_LE(c.recoveries.size(), 6u);
      EXPECT_TRUE(c.recoveries.back().path_found);
      EXPECT_TRUE(std::isfinite(c.goal_distance));
      EXPECT_TRUE(ClearOnTruth(c.route_after, options.scenario, true));
      EXPECT_LE(c.path_length,
                (1 + options.planner_recovery_tolerance) * c.optimal_length);
    }
  }
}

// The shortcut maze opens a gap at the far end of the wall while the robot
// drives round the near end. From there the gap is seen edge-on, if at all:
// D* Lite, which meets the change at the wall's near end, cannot use it on
// that trip. Driving the mission again from the start (the belief kept),
// both planners take the shortcut.
TEST(RunNavigation, PlannersTakeTheShortcutOnALaterTrip) {
  for (const int trips : {0, 3}) {
    SCOPED_TRACE("trips " + std::to_string(trips));
    NavOptions options;
    options.scenario = BuiltinScenario("shortcut-maze", kData);
    options.controllers = ParseNavControllers("planner,dstar");
    options.planner_trips = trips;
    const NavResult r = RunNavigation(options);
    const NavScenario& s = options.scenario;
    const auto in_gap = [&](const Eigen::Vector2d& p) {  // cell [3, 8]
      const Eigen::Vector2d cell = (p - s.origin) / s.cell_size;
      return cell.y() > 3 && cell.y() < 4 && cell.x() > 8 && cell.x() < 9;
    };
    for (const NavControllerResult& c : r.controllers) {
      SCOPED_TRACE(c.controller.name);
      EXPECT_LE(static_cast<int>(c.trips.size()), 1 + trips);
      std::set<int> through_gap;  // the trips, as the trajectory numbers them
      for (const NavTrajectoryPoint& p : c.trajectory) {
        if (p.time > c.change_time && in_gap(p.position)) {
          through_gap.insert(p.episode);
        }
      }
      if (c.controller.name == "dstar") EXPECT_EQ(through_gap.count(-1), 0u);
      if (trips == 0) {
        EXPECT_EQ(c.trips.size(), 1u);
        continue;
      }
      ASSERT_GE(c.trips.size(), 2u);
      const auto later = through_gap.lower_bound(1);  // a trip from the start
      ASSERT_NE(later, through_gap.end());
      const NavTripRecord& trip = c.trips[*later];
      EXPECT_LT(trip.length, r.optimal_before);  // shorter than the old way
    }
    if (trips > 0) {
      // D* Lite's trip is the grid's optimum, and ends the trips.
      const NavControllerResult& dstar = r.controllers[1];
      ASSERT_GT(dstar.optimal_trip(), 0);
      EXPECT_EQ(dstar.optimal_trip() + 1, static_cast<int>(dstar.trips.size()));
      EXPECT_NEAR(dstar.trips.back().length, r.optimal_after, 1e-6);
    }
  }
}

// What the learners are told: with cells or a flag, the volitional rule
// spikes at the map's Om event; told nothing, it runs at its floor until its
// own drop rule fires, and the map's events are still recorded (the
// detection is the map's, whoever hears of it).
TEST(RunNavigation, NotificationLevelsDecideWhetherTheMapsEventSpikesEpsilon) {
  for (const NotifyLevel notify :
       {NotifyLevel::kCells, NotifyLevel::kFlag, NotifyLevel::kNone}) {
    SCOPED_TRACE(core::NameOf(notify, NotifyLevelNames()));
    NavOptions options;
    options.scenario = BuiltinScenario("frozenlake4x4", kData);
    options.controllers = ParseNavControllers("learner");
    options.seed = 3;
    options.notify = notify;
    const NavControllerResult c = RunNavigation(options).controllers[0];
    ASSERT_GT(c.detection.detected, 0);
    double first_after = -1;
    for (const NavEpisodeRecord& e : c.episodes) {
      if (e.post_event) {
        first_after = e.epsilon;
        break;
      }
    }
    const double floor = options.agent.volitional.floor;
    if (notify == NotifyLevel::kNone) {
      EXPECT_DOUBLE_EQ(first_after, floor);
    } else {
      double most = 0;
      for (const NavEpisodeRecord& e : c.episodes) {
        if (e.post_event) most = std::max(most, e.epsilon);
      }
      EXPECT_GT(most, floor);
    }
  }
  NavOptions options;
  options.notify = NotifyLevel::kNone;
  EXPECT_EQ(options.LearnerAgentConfig().volitional.trigger,
            learning::VolitionalTrigger::kDrop);
  options.notify = NotifyLevel::kFlag;
  EXPECT_EQ(options.LearnerAgentConfig().volitional.trigger,
            learning::VolitionalTrigger::kOmEvent);
}

// Every controller of `a` ran as its namesake in `b`: the same episodes,
// recovery and path.
void ExpectSameRuns(const NavResult& a, const NavResult& b) {
  ASSERT_EQ(a.controllers.size(), b.controllers.size());
  for (size_t i = 0; i < a.controllers.size(); ++i) {
    const auto& x = a.controllers[i];
    const auto& y = b.controllers[i];
    SCOPED_TRACE(x.controller.name);
    EXPECT_EQ(x.controller.name, y.controller.name);
    EXPECT_EQ(x.pre_episodes, y.pre_episodes);
    EXPECT_EQ(x.recovery_episodes, y.recovery_episodes);
    EXPECT_EQ(x.recovery_time, y.recovery_time);
    ASSERT_EQ(x.episodes.size(), y.episodes.size());
    for (size_t k = 0; k < x.episodes.size(); ++k) {
      EXPECT_EQ(x.episodes[k].episode_return, y.episodes[k].episode_return);
      EXPECT_EQ(x.episodes[k].steps, y.episodes[k].steps);
    }
    ASSERT_EQ(x.trajectory.size(), y.trajectory.size());
    for (size_t k = 0; k < x.trajectory.size(); ++k) {
      EXPECT_EQ(x.trajectory[k].position, y.trajectory[k].position);
    }
  }
}

TEST(RunNavigation, TheSameSeedGivesTheSameRun) {
  ExpectSameRuns(Navigate("frozenlake4x4", "learner,hybrid", 8),
                 Navigate("frozenlake4x4", "learner,hybrid", 8));
}

// The event walls the goal in: nobody can recover, and every controller says
// so within its budget.
TEST(RunNavigation, AGoalCutOffIsReportedAsNotRecovered) {
  NavOptions options;
  options.scenario = ParseScenario(R"(world:
  grid: |
    .....
    .....
    .....
start: [0, 0]
goal: [2, 4]
events:
  - block: [[1, 4], [2, 3], [1, 3]]
episodes: 15
max_steps: 20
timing:
  min_episodes: 5
  max_episodes: 40
)",
                                   "walled.yaml");
  options.seed = 2;
  const NavResult r = RunNavigation(options);
  EXPECT_TRUE(std::isnan(r.optimal_after));
  for (const NavControllerResult& c : r.controllers) {
    SCOPED_TRACE(c.controller.name);
    EXPECT_FALSE(c.recovered);
    EXPECT_TRUE(std::isnan(c.recovery_time));
  }
}

// The issue's example: a 4096 x 4096 abstraction with 8 actions is refused
// before anything is allocated, with the estimate in the message.
TEST(NavOptions, RefusesAScenarioOverTheMemoryCap) {
  NavOptions options;
  options.scenario =
      GridNavScenario("huge", "4096 x 4096 open cells",
                      std::vector<std::string>(4096, std::string(4096, '.')),
                      {0, 0}, {4095, 4095}, {});
  options.scenario.eight_connected = true;
  EXPECT_THAT([&] { options.Validate(); },
              ::testing::ThrowsMessage<core::InputError>(::testing::AllOf(
                  ::testing::HasSubstr("scenario huge (4096 x 4096 cells, 8 "
                                       "actions, 3 controllers"),
                  ::testing::HasSubstr("more than the memory cap of 2.00 "
                                       "GiB"))));
}

TEST(NavOptions, RefusesAnUnboundedPlanner) {
  NavOptions options;
  options.planner_time_limit = std::numeric_limits<double>::infinity();
  EXPECT_THROW(options.ValidateSettings(), core::InputError);
  options.planner_time_limit = 1;
  options.planner_iterations = 0;
  EXPECT_THROW(options.ValidateSettings(), core::InputError);
}

// Controllers on two threads: every result as on one (each has its own world;
// learners and hybrids fork their rule's pre-trained one).
TEST(RunNavigation, ThreadsDoNotChangeTheResults) {
  NavOptions options;
  options.scenario = BuiltinScenario("frozenlake4x4", kData);
  options.controllers = ParseNavControllers("planner,hybrid,learner,fixed");
  options.seed = 3;
  options.episodes = 40;
  ExpectSameRuns(RunNavigation(options, {}, 1), RunNavigation(options, {}, 2));
  EXPECT_THAT([&] { RunNavigation(options, {}, 0); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("threads = 0 is invalid")));
}

}  // namespace
}  // namespace volohm::navigation
