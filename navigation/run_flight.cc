#include "navigation/run_flight.h"

#include <algorithm>
#include <memory>

#include "core/check.h"
#include "core/parallel.h"
#include "navigation/flight_controllers.h"
#include "planning/ompl_planner.h"

namespace volohm::navigation {

void FlightOptions::Validate() const {
  scenario.Validate();
  settings.ValidateSettings();
  for (const NavController& c : settings.controllers) {
    VOLOHM_THROW_UNLESS(
        c.kind != NavControllerKind::kPlanner ||
            c.planner != planning::PlannerKind::kDStarLite,
        "controller '" << c.name << "' on flight scenario '" << scenario.name
                       << "': D* Lite repairs its plan on the ground's "
                          "cells; expected an OMPL planner (rrtconnect, "
                          "rrtstar, informedrrtstar, prmstar, bitstar) or "
                          "planner:astar (A* over the cubes, replanned)");
  }
}

int FlightOptions::EpisodeBudget() const {
  return settings.episodes > 0 ? settings.episodes : scenario.episodes;
}

long FlightOptions::ProgressUnits() const {
  return static_cast<long>(settings.controllers.size()) * EpisodeBudget() +
         static_cast<long>(settings.PretrainedRules().size()) *
             scenario.timing.max_episodes;
}

std::optional<std::string> FlightRefusal(const FlightWorld& before,
                                         const FlightWorld& after) {
  const FlightScenario& s = before.scenario();
  if (FlightEdges(before).FewestSubgoals(s.start, s.goal) < 0) {
    return "no route of cubes leads from the start " + core::CellText(s.start) +
           " to the goal " + core::CellText(s.goal) +
           " on the truth before any event; expected one (navigate --dry-run "
           "counts the blocked cubes)";
  }
  if (!s.expect_recovery ||
      FlightEdges(after).FewestSubgoals(s.start, after.goal()) >= 0) {
    return std::nullopt;
  }
  std::string events;
  for (const FlightEvent& e : s.events) {
    events += (events.empty() ? "" : "; ") + FlightEventText(s, e);
  }
  return "after its events (" + events +
         ") no route of cubes leads from the start " + core::CellText(s.start) +
         " to the goal " + core::CellText(after.goal()) +
         " on the truth, so no controller can recover; expected one, or "
         "expect_recovery: false in the scenario to run it anyway";
}

void RequireFlyable(const FlightScenario& scenario) {
  const FlightWorld before(scenario, 0);  // throws for a start or goal
  const std::unique_ptr<FlightWorld> after = before.Fork();
  after->ApplyEvents();
  if (const auto refusal = FlightRefusal(before, *after)) {
    throw core::InputError("scenario '" + scenario.name + "': " + *refusal);
  }
}

FlightResult RunFlight(const FlightOptions& options,
                       const std::function<void(long)>& progress, int threads) {
  options.Validate();
  VOLOHM_THROW_UNLESS(threads >= 1,
                      "threads = " << threads << " is invalid; expected >= 1");
  planning::SeedOmplProcess(options.settings.seed);
  FlightResult result;
  result.options = options;
  std::unique_ptr<FlightTruths> truths;
  {
    FlightWorld before(options.scenario, 0);
    std::unique_ptr<FlightWorld> after = before.Fork();
    after->ApplyEvents();
    truths = std::make_unique<FlightTruths>(before, *after);
    result.start_point = before.Centre(options.scenario.start);
    result.goal_point = after->Centre(after->goal());
    result.subgoals_before = truths->fewest_before;
    result.subgoals_after = truths->fewest_after;
    result.optimal_before = FineOptimum(before).LengthFrom(result.start_point);
    result.optimal_after = truths->optimum_after.LengthFrom(result.start_point);
    result.truth_before = before.TrueBlockedCells();
    result.truth_after = after->TrueBlockedCells();
  }
  // As RunNavigation: the planners and the pre-training first, then the
  // learners and hybrids, each on a fork of its rule's pre-trained learner.
  const std::vector<NavController>& specs = options.settings.controllers;
  result.controllers.resize(specs.size());
  const std::vector<std::string> rules = options.settings.PretrainedRules();
  std::vector<int> planners, learners;
  for (int i = 0; i < static_cast<int>(specs.size()); ++i) {
    (specs[i].kind == NavControllerKind::kPlanner ? planners : learners)
        .push_back(i);
    if (specs[i].kind == NavControllerKind::kPlanner &&
        !planning::IsRepeatable(specs[i].planner)) {
      threads = 1;
    }
  }
  std::vector<std::unique_ptr<FlightLearner>> pretrained(rules.size());
  const int first_stage = static_cast<int>(planners.size() + rules.size());
  core::ParallelFor(first_stage, threads, [&](int task) {
    if (task < static_cast<int>(planners.size())) {
      const int i = planners[task];
      result.controllers[i] =
          FlightPlanner(options, *truths).Run(specs[i], progress);
      return;
    }
    const size_t rule = task - planners.size();
    pretrained[rule] =
        std::make_unique<FlightLearner>(options, rules[rule], *truths);
    pretrained[rule]->Pretrain(progress);
  });
  core::ParallelFor(static_cast<int>(learners.size()), threads, [&](int task) {
    const int i = learners[task];
    const size_t rule =
        std::find(rules.begin(), rules.end(), specs[i].rule) - rules.begin();
    std::unique_ptr<FlightLearner> controller;
    if (specs[i].kind == NavControllerKind::kHybrid) {
      controller = std::make_unique<FlightHybrid>(*pretrained[rule]);
    } else {
      controller = std::make_unique<FlightLearner>(*pretrained[rule]);
    }
    result.controllers[i] = controller->Run(specs[i], progress);
  });
  return result;
}

}  // namespace volohm::navigation
