#include "navigation/run_navigation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "core/check.h"
#include "core/memory_budget.h"
#include "core/parallel.h"
#include "core/split.h"
#include "navigation/internal/controller_support.h"
#include "navigation/learner_controller.h"
#include "navigation/nav_world.h"
#include "navigation/planner_controller.h"
#include "planning/ompl_planner.h"

namespace volohm::navigation {

std::vector<NavController> ParseNavControllers(const std::string& list) {
  std::vector<NavController> controllers;
  for (const std::string& item : core::SplitCommaList(list)) {
    NavController c;
    const size_t colon = item.find(':');
    const std::string kind = item.substr(0, colon);
    if (colon != std::string::npos) c.rule = item.substr(colon + 1);
    const auto& rules = learning::KnownAgentNames();
    if (colon == std::string::npos &&
        std::find(rules.begin(), rules.end(), item) != rules.end()) {
      c.kind = NavControllerKind::kLearner;  // a rule alone names a learner
      c.rule = item;
    } else if (kind == "planner" || item == "dstar") {
      c.kind = NavControllerKind::kPlanner;
      c.rule.clear();
      if (item == "dstar") {
        c.planner = planning::PlannerKind::kDStarLite;
      } else if (colon != std::string::npos) {
        try {
          c.planner = planning::ParsePlannerKind(item.substr(colon + 1));
        } catch (const core::InputError& e) {
          VOLOHM_THROW_UNLESS(false,
                              "controller '" << item << "': " << e.what());
        }
      }
    } else if (kind == "learner") {
      c.kind = NavControllerKind::kLearner;
    } else if (kind == "hybrid") {
      c.kind = NavControllerKind::kHybrid;
    } else {
      VOLOHM_THROW_UNLESS(false, "unknown controller '" << item
                                                        << "'; expected "
                                                        << kControllersHelp);
    }
    if (c.learns()) {
      const auto& names = learning::KnownAgentNames();
      VOLOHM_THROW_UNLESS(
          std::find(names.begin(), names.end(), c.rule) != names.end(),
          "controller '" << item << "': unknown rule '" << c.rule << "'");
    }
    c.name = item;
    for (const NavController& other : controllers) {
      VOLOHM_THROW_UNLESS(other.kind != c.kind || other.rule != c.rule ||
                              other.planner != c.planner,
                          "controllers '"
                              << other.name << "' and '" << item
                              << "' are the same controller, listed twice; "
                                 "expected each once");
    }
    controllers.push_back(c);
  }
  VOLOHM_THROW_UNLESS(!controllers.empty(),
                      "no controller in '" << list << "'");
  return controllers;
}

const core::EnumNames<NotifyLevel>& NotifyLevelNames() {
  static const core::EnumNames<NotifyLevel> names = {
      {"none", NotifyLevel::kNone},
      {"flag", NotifyLevel::kFlag},
      {"cells", NotifyLevel::kCells}};
  return names;
}

learning::AgentConfig NavOptions::LearnerAgentConfig() const {
  learning::AgentConfig config = agent;
  if (notify == NotifyLevel::kNone &&
      config.volitional.trigger == learning::VolitionalTrigger::kOmEvent) {
    config.volitional.trigger = learning::VolitionalTrigger::kDrop;
  }
  return config;
}

learning::AgentConfig NavOptions::DefaultNavAgentConfig() {
  learning::AgentConfig config;
  // Triggered by the map's Om events, not by a drop in return.
  config.volitional.trigger = learning::VolitionalTrigger::kOmEvent;
  // Optimistic initial values: unexplored subgoals look worth trying, so a
  // learner explores a map of hundreds of cells in tens of episodes rather
  // than random-walking to its first goal.
  config.learner.initial_q = 1.0;
  config.learner.gamma = 0.95;
  return config;
}

void NavOptions::Validate() const {
  scenario.Validate();
  ValidateSettings();
  // What grows with the scenario: two agents per learner or hybrid (its
  // pre-training and its recovering fork), and the worlds alive at once (the
  // controllers run in parallel): one per controller and one pre-trained per
  // rule, each a belief filled over the map's whole height band
  // (mapping::kBytesPerOctreeVoxel, and kBytesPerMirroredVoxel for its
  // insertion) and the lidar ranges it keeps; with keep_beliefs, two copies
  // of each controller's belief (before and after the change).
  const double states = static_cast<double>(scenario.rows) * scenario.cols;
  const int actions = scenario.eight_connected ? 8 : 4;
  // And what every run holds whatever its size (the planner's and the
  // octree's set-up, the traces of a few hundred episodes): at most 5 MiB
  // measured, on frozenlake8x8 (tests/apps/hostile_input_test.cc).
  constexpr double kFixedBytes = 8 << 20;
  double bytes = kFixedBytes;
  for (const NavController& c : controllers) {
    if (c.learns()) {
      bytes += 2 * learning::AgentTableBytes(c.rule, states, actions);
    }
  }
  const double side = scenario.cell_size / scenario.voxel_size;
  const double layers =
      std::max(1.0, (scenario.z_max - scenario.z_min) / scenario.voxel_size);
  const double voxels = states * side * side * layers;
  const double worlds =
      static_cast<double>(controllers.size() + PretrainedRules().size());
  const double beams = scenario.lidar.beams;
  const double kept_places =
      std::min(static_cast<double>(NavWorld::kMaxKeptPlaces),
               NavWorld::kMaxKeptBeams / beams);
  bytes += worlds * (voxels * (mapping::kBytesPerOctreeVoxel +
                               mapping::kBytesPerMirroredVoxel) +
                     kept_places * (beams * sizeof(std::optional<double>) +
                                    NavWorld::kBytesPerKeptPlace));
  if (keep_beliefs) {
    bytes += 2.0 * controllers.size() * voxels * mapping::kBytesPerOctreeVoxel;
  }
  std::ostringstream what;
  what << "scenario " << scenario.name << " (" << scenario.rows << " x "
       << scenario.cols << " cells, " << actions << " actions, "
       << controllers.size() << " controllers, voxels of "
       << scenario.voxel_size << " m)";
  core::RequireMemory(bytes, what.str());
}

void NavOptions::ValidateSettings() const {
  VOLOHM_THROW_UNLESS(!controllers.empty(), "no controller chosen");
  VOLOHM_THROW_UNLESS(episodes >= 0,
                      "episodes = " << episodes << ", expected >= 0");
  VOLOHM_THROW_UNLESS(
      planner_time_limit > 0 && std::isfinite(planner_time_limit),
      "planner time limit = " << planner_time_limit
                              << " s, expected a finite time > 0");
  VOLOHM_THROW_UNLESS(
      planner_iterations > 0,
      "planner iterations = " << planner_iterations << ", expected > 0");
  VOLOHM_THROW_UNLESS(
      planner_recovery_tolerance >= 0 &&
          std::isfinite(planner_recovery_tolerance),
      "planner recovery tolerance = " << planner_recovery_tolerance
                                      << ", expected a finite share >= 0");
  rewards.Validate();
  agent.Validate();
  VOLOHM_THROW_UNLESS(
      planner_replan_period >= 0 && std::isfinite(planner_replan_period),
      "planner replan_period = " << planner_replan_period
                                 << " s, expected >= 0 (0: never)");
  VOLOHM_THROW_UNLESS(planner_keep_margin >= 0 && planner_keep_margin < 1,
                      "planner keep_margin = " << planner_keep_margin
                                               << ", expected a share in "
                                                  "[0, 1)");
  planner_recovery.Validate();
  VOLOHM_THROW_UNLESS(planner_trips >= 0,
                      "planner trips = " << planner_trips
                                         << ", expected >= 0 (0: the trip the "
                                            "change meets alone)");
  VOLOHM_THROW_UNLESS(local_radius >= 0,
                      "local_radius = " << local_radius << ", expected >= 0");
}

int NavControllerResult::optimal_trip() const {
  for (size_t i = 1; i < trips.size(); ++i) {
    if (trips[i].optimal) return static_cast<int>(i);
  }
  return -1;
}

std::string NavOptions::ControllerList() const {
  std::string list;
  for (const NavController& c : controllers) {
    list += (list.empty() ? "" : ",") + c.name;
  }
  return list;
}

std::vector<std::string> NavOptions::PretrainedRules() const {
  std::vector<std::string> rules;
  for (const NavController& c : controllers) {
    if (c.learns() &&
        std::find(rules.begin(), rules.end(), c.rule) == rules.end()) {
      rules.push_back(c.rule);
    }
  }
  return rules;
}

long NavOptions::ProgressUnits() const {
  return static_cast<long>(controllers.size()) * EpisodeBudget() +
         static_cast<long>(PretrainedRules().size()) *
             scenario.timing.max_episodes;
}

int NavOptions::EpisodeBudget() const {
  return episodes > 0 ? episodes : scenario.episodes;
}

NavResult RunNavigation(const NavOptions& options,
                        const std::function<void(long)>& progress,
                        int threads) {
  options.Validate();
  VOLOHM_THROW_UNLESS(threads >= 1,
                      "threads = " << threads << " is invalid; expected >= 1");
  planning::SeedOmplProcess(options.seed);
  NavResult result;
  result.options = options;
  {
    NavWorld world(options.scenario, 0);
    result.optimal_before = internal::OptimalLength(world);
    result.truth_before = world.TrueBlockedCells();
    result.start_point = world.Centre(options.scenario.start);
    world.ApplyEvents();
    result.optimal_after = internal::OptimalLength(world);
    result.truth_after = world.TrueBlockedCells();
    result.goal_point = world.Centre(world.goal());
  }
  // One pre-trained learner per rule; every learner and hybrid recovers on
  // a fork of its rule's. First the planners' runs and the pre-training, in
  // parallel, then the learners' and hybrids' runs.
  const std::vector<NavController>& specs = options.controllers;
  result.controllers.resize(specs.size());
  const std::vector<std::string> rules = options.PretrainedRules();
  std::vector<int> planners, learners;
  for (int i = 0; i < static_cast<int>(specs.size()); ++i) {
    (specs[i].kind == NavControllerKind::kPlanner ? planners : learners)
        .push_back(i);
  }
  // OMPL planners that are repeatable in a sequential run only (their
  // samplers draw from OMPL's process-wide seed stream in creation order)
  // keep the run on one thread, so that its results stay its own.
  for (const int i : planners) {
    if (!planning::IsGridPlanner(specs[i].planner) &&
        !planning::IsRepeatable(specs[i].planner)) {
      threads = 1;
    }
  }
  std::vector<std::unique_ptr<LearnerController>> pretrained(rules.size());
  const int first_stage = static_cast<int>(planners.size() + rules.size());
  core::ParallelFor(first_stage, threads, [&](int task) {
    if (task < static_cast<int>(planners.size())) {
      const int i = planners[task];
      result.controllers[i] =
          PlannerController(options).Run(specs[i], progress);
      return;
    }
    const size_t rule = task - planners.size();
    pretrained[rule] =
        std::make_unique<LearnerController>(options, rules[rule]);
    pretrained[rule]->Pretrain(progress);
  });
  core::ParallelFor(static_cast<int>(learners.size()), threads, [&](int task) {
    const int i = learners[task];
    const size_t rule =
        std::find(rules.begin(), rules.end(), specs[i].rule) - rules.begin();
    std::unique_ptr<Controller> controller;
    if (specs[i].kind == NavControllerKind::kHybrid) {
      controller = std::make_unique<HybridController>(*pretrained[rule]);
    } else {
      controller = std::make_unique<LearnerController>(*pretrained[rule]);
    }
    result.controllers[i] = controller->Run(specs[i], progress);
  });
  return result;
}

}  // namespace volohm::navigation
