// `volohm navigate` as a library call: one scenario, its Om event, and the
// controllers that must recover from it (navigation/controller.h: the
// planner, the learners and the hybrid), each on its own copy of the world
// with the same seed and sensor.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/grid.h"
#include "learning/agent_factory.h"
#include "mapping/world_model.h"
#include "navigation/planner_recovery.h"
#include "navigation/scenario.h"
#include "navigation/subgoal_nav_env.h"
#include "planning/planner.h"

namespace volohm::navigation {

enum class NavControllerKind { kPlanner, kLearner, kHybrid };

struct NavController {
  NavControllerKind kind = NavControllerKind::kLearner;
  std::string rule = "volitional";  // learners and hybrids: MakeAgent's names
  // Planner controllers: OMPL's on the belief's octree, or a grid search
  // (A*, D* Lite) on its abstraction.
  planning::PlannerKind planner = planning::PlannerKind::kRrtConnect;
  std::string name;  // "planner", "dstar", "learner", "hybrid", ...
  bool learns() const { return kind != NavControllerKind::kPlanner; }
};

// The controllers' names, the same in every command (navigate, compare):
// planner[:PLANNER], dstar (planner:dstar), learner[:RULE], hybrid[:RULE], or
// a RULE alone for learner:RULE.
inline constexpr const char* kControllersHelp =
    "planner[:PLANNER], dstar, learner[:RULE], hybrid[:RULE], or a RULE alone "
    "for learner:RULE; PLANNER is rrtconnect (default), dstar (D* Lite on the "
    "belief's cells), astar, rrtstar, informedrrtstar, prmstar or bitstar; "
    "RULE is fixed, random, volitional (default), volitional-local, vdbe, "
    "ph-reset, dyna-q or dyna-q-plus";

// "planner,learner,hybrid" (kControllersHelp); a controller is named as
// written. Throws InputError naming an unknown entry or rule, and one
// listed twice (learner and learner:volitional are one).
std::vector<NavController> ParseNavControllers(const std::string& list);

// What the learners and hybrids are told when the map's change detector sees
// a change (after NS-Gym's notification levels): nothing (they must find the
// change from their own returns: the volitional drop trigger, Page-Hinkley),
// that something changed (a global spike; volitional-local falls back to
// it), or which cells changed (an Om event with its cells).
enum class NotifyLevel { kNone, kFlag, kCells };
const core::EnumNames<NotifyLevel>& NotifyLevelNames();  // none, flag, cells

struct NavOptions {
  NavScenario scenario;
  std::vector<NavController> controllers =
      ParseNavControllers("planner,learner,hybrid");
  uint64_t seed = 1;
  int episodes = 0;  // post-event budget; 0: the scenario's
  learning::AgentConfig agent = DefaultNavAgentConfig();
  SubgoalNavOptions rewards;
  double planner_time_limit = 1.0;  // seconds per OMPL call (a guard)
  long planner_iterations = 20000;  // per OMPL call: the budget that repeats
  // The planner has recovered once it (re)plans a path valid on the truth
  // at most (1 + this) times the any-angle optimum from where it stands.
  double planner_recovery_tolerance = 0.25;
  // Planner controllers, after Nav2: a periodic replan (its planner server
  // runs at 1 Hz; 0: replan only when the path turns invalid), whose path is
  // taken only when shorter than the rest of the current one by
  // `planner_keep_margin`; and recovery behaviours when the belief holds no
  // path (navigation/planner_recovery.h).
  double planner_replan_period = 1.0;
  double planner_keep_margin = 0.1;
  RecoveryOptions planner_recovery;
  // Planner controllers drive the mission again from the start after the
  // trip the change met, the belief kept (a robot on a repeated route;
  // Sutton and Barto's episodes), until a trip is driven within the recovery
  // tolerance of the truth's optimum from the start, at most this many times
  // (0: the change's trip alone). A change that only opens a shorter way (a
  // shortcut) is often seen from its far side, too late for the trip under
  // way: only a later trip can take it.
  int planner_trips = 3;
  // volitional-local: the cells (Chebyshev distance) around an event's cells
  // where its spike applies.
  int local_radius = 2;
  // With kNone, a volitional rule triggered by Om events alone is triggered
  // by the drop in return instead (the paper's rule), and the hybrid
  // re-seeds when its rule's own detector fires.
  NotifyLevel notify = NotifyLevel::kCells;
  // Whether each controller's result keeps copies of its belief just before
  // the change and at the end (NavControllerResult::belief_before, _after).
  bool keep_beliefs = false;
  void Validate() const;
  // Everything but the scenario.
  void ValidateSettings() const;
  // Post-event episodes allowed: `episodes`, or the scenario's when 0.
  int EpisodeBudget() const;
  // "planner,learner,hybrid": the controllers' names, comma-separated.
  std::string ControllerList() const;
  // The rules of the learners and hybrids, each once, in the order listed:
  // one pre-training each.
  std::vector<std::string> PretrainedRules() const;
  // The work RunNavigation reports through its progress callback: each
  // rule's pre-training at most, and every controller's budget.
  long ProgressUnits() const;

  // The keys of `navigate --config` and of the `config` block of its
  // summary.json (core/serialize.h); the scenario is not among them.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("seed", seed);
    a->Visit("episodes", episodes);
    a->Custom(
        "controllers", [&] { return nlohmann::json(ControllerList()); },
        [&](const nlohmann::json& j) {
          VOLOHM_THROW_UNLESS(j.is_string(),
                              "expected a comma-separated list of "
                              "controllers, got "
                                  << core::JsonText(j));
          controllers = ParseNavControllers(j.get<std::string>());
        });
    a->Visit("local_radius", local_radius);
    a->Visit("notify", notify, NotifyLevelNames());
    a->Group("rewards", [&](auto* g) {
      g->Visit("goal", rewards.goal_reward);
      g->Visit("hazard", rewards.hazard_reward);
      g->Visit("step", rewards.step_reward);
    });
    a->Group("planner", [&](auto* g) {
      g->Visit("time_limit", planner_time_limit);
      g->Visit("iterations", planner_iterations);
      g->Visit("recovery_tolerance", planner_recovery_tolerance);
      g->Visit("replan_period", planner_replan_period);
      g->Visit("keep_margin", planner_keep_margin);
      g->Visit("trips", planner_trips);
      g->Group("recovery", [&](auto* r) {
        r->Custom(
            "behaviours",
            [&] { return nlohmann::json(planner_recovery.BehavioursText()); },
            [&](const nlohmann::json& j) {
              VOLOHM_THROW_UNLESS(j.is_string(),
                                  "expected a comma-separated list of "
                                  "recovery behaviours, got "
                                      << core::JsonText(j));
              planner_recovery.behaviours =
                  RecoveryOptions::ParseBehaviours(j.get<std::string>());
            });
        r->Visit("tries", planner_recovery.tries);
        r->Visit("clear_radius", planner_recovery.clear_radius);
        r->Visit("backup_distance", planner_recovery.backup_distance);
        r->Visit("wait", planner_recovery.wait);
      });
    });
    agent.Serialize(a);
  }

  static learning::AgentConfig DefaultNavAgentConfig();
  // `agent` as the learners run it at this notification level.
  learning::AgentConfig LearnerAgentConfig() const;
};

struct NavEpisodeRecord {
  int index = 0;  // counted from the first episode
  bool post_event = false;
  double episode_return = 0;
  int steps = 0;
  double epsilon = 0;
  std::string outcome;  // how it ended: goal, a hazard, truncated
  double sim_time = 0;  // simulated seconds at its end
};

// An Om event and its verdict (navigation/change_attribution.h).
struct NavEventRecord {
  std::string verdict;         // "detection", "repeat" or "false_alarm"
  std::string type;            // the change's kind ("block", "unblock"), or
                               // "false_alarm"
  std::string source;          // "map": the change detector
  int change = -1;             // the scenario's event it detected or repeated
  double true_time = NAN;      // when the world changed; NaN before
  double detected_time = NAN;  // simulated seconds
  double latency = NAN;        // a detection's, from the true change
  std::vector<core::Cell> cells;
  std::vector<uint8_t> turned_blocked;  // per cell: 1 blocked, 0 free
};

// How one run's change detection went (navigation/change_attribution.h).
struct NavDetection {
  int changes = 0;   // the true map changes (block and unblock events) made
  int detected = 0;  // of them, detected before the run ended
  int missed() const { return changes - detected; }
  double latency = NAN;  // seconds from the change to its first detection
  int repeats = 0;       // later events that saw a change again
  // Om events that saw a true change (detections and repeats; one event may
  // detect several changes).
  int true_events = 0;
  int false_alarms_before = 0;  // while the world was static
  int false_alarms_after = 0;
  long scans_before = 0;  // scans of the static world
  // Whether the robot came within the lidar's range of a changed cell after
  // the change.
  bool in_range = false;
};

struct NavTrajectoryPoint {
  double time = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  // Learners: the episode. Planner controllers: -1 on the trip the change
  // meets, then k on the k-th driven again from the start (NavTripRecord).
  int episode = -1;
};

// A planner's trip after the change: the change's own (from where the robot
// stood) and each driven again from the start.
struct NavTripRecord {
  double start_time = NAN;  // simulated seconds
  double length = NAN;      // metres driven to the goal (NaN: never reached)
  double optimum = NAN;     // the truth's, from where the trip began
  // Whether `length` is within the recovery tolerance of `optimum`.
  bool optimal = false;
};

struct NavControllerResult {
  NavController controller;
  bool mastered = false;  // learners: before the event (the planner: true)
  int pre_episodes = 0;
  bool recovered = false;
  double change_time = NAN;    // simulated seconds when the world changed
  double recovery_time = NAN;  // simulated seconds from the true change
  // Simulated seconds from the true change to the end of the run: the
  // censoring time of a run that did not recover (NaN if the change never
  // came). For planner controllers the run includes their later trips
  // (NavOptions::planner_trips), and a recovery may come on one: its time
  // then counts the trips driven before it, and the recovery fields below
  // (path_length, optimal_length, route_after), collisions and replans cover
  // every trip after the change.
  double post_time = NAN;
  int recovery_episodes = -1;  // learners; -1 when not recovered
  int hazards = 0;             // during recovery
  long collisions = 0;         // during recovery
  // Metres, at recovery: learners, the greedy route from the start against
  // A* on the changed true cells (their own neighbours); the planner, its
  // path from where it recovered against the any-angle optimum from there.
  double path_length = NAN;
  double optimal_length = NAN;
  // Metres driven from the change until the robot first reached the goal
  // (NaN if it never did), and the optimum from where it stood at the change
  // on the truth, in its own motions: learners from the start (where their
  // next episode began), over their neighbours; the planner from its
  // position, any-angle.
  double goal_distance = NAN;
  double goal_optimum = NAN;
  NavDetection detection;
  double compute_ms = 0;
  // Where compute_ms went (NavWorld::Timings), planning (OMPL calls and path
  // re-checks), and the rest: learning and bookkeeping.
  double sensing_ms = 0;
  double mapping_ms = 0;
  double checking_ms = 0;
  double planning_ms = 0;
  double learning_ms() const {
    return compute_ms - sensing_ms - mapping_ms - checking_ms - planning_ms;
  }
  int decisions = 0;  // subgoals chosen (learners), pieces driven (planner)
  int replans = 0;    // planner: replans after the change
  // Planner controllers: the recovery behaviours they ran, from the start,
  // and their trips after the change.
  std::vector<NavRecoveryRecord> recoveries;
  std::vector<NavTripRecord> trips;
  // The first trip from the start driven within the tolerance (1 for the
  // first after the change's), or -1.
  int optimal_trip() const;
  std::vector<NavEventRecord> events;
  std::vector<NavEpisodeRecord> episodes;
  std::vector<NavTrajectoryPoint> trajectory;
  std::vector<Eigen::Vector2d> route_before;  // world metres
  std::vector<Eigen::Vector2d> route_after;
  // The belief at the end, projected onto the floor (GridAbstraction's
  // columns, `belief_column_size` metres each, from the scenario's origin).
  core::Grid<mapping::CellState> belief_after;
  double belief_column_size = 0;
  // The abstract belief's history (NavWorld::belief_log), from the first
  // scan of the run, pre-training included.
  std::vector<BeliefCellChange> belief_changes;
  // The whole beliefs (octrees) just before the change and at the end, when
  // NavOptions::keep_beliefs asks for them; null otherwise.
  std::shared_ptr<const mapping::WorldModel> belief_octree_before;
  std::shared_ptr<const mapping::WorldModel> belief_octree_after;
};

struct NavResult {
  NavOptions options;
  double optimal_before = NAN;  // metres, A* on the true cells
  double optimal_after = NAN;
  // The true blocked cells before and after the change (1 = blocked), and
  // the centres of the start and of the goal after it, world metres.
  core::Grid<uint8_t> truth_before;
  core::Grid<uint8_t> truth_after;
  Eigen::Vector2d start_point = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_point = Eigen::Vector2d::Zero();
  std::vector<NavControllerResult> controllers;
};

// `progress(units)` reports work done, NavOptions::ProgressUnits() in all:
// an episode is a unit; a phase that ends early (mastery, recovery) credits
// the episodes it did not need; the planner's run counts as its budget.
// The controllers run on up to `threads` threads (each on its own world, a
// learner's and a hybrid's forked from their rule's pre-trained one), so the
// results do not depend on it, as long as the planners' iteration budget
// binds before their time-limit guard; a run with an OMPL planner that is
// repeatable in a sequential run only (planning::IsRepeatable) stays on one
// thread. `progress` must be thread-safe (core::Progress is).
NavResult RunNavigation(const NavOptions& options,
                        const std::function<void(long)>& progress = {},
                        int threads = 1);

}  // namespace volohm::navigation
