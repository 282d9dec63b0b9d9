// What the ground's and the flight's dry runs (scenario_preview.cc,
// flight_preview.cc) print alike: when the events happen and what a run
// costs at most. Internal to navigation/.
#pragma once

#include <functional>
#include <string>

#include "core/text_table.h"
#include "navigation/internal/controller_support.h"
#include "navigation/scenario.h"

namespace volohm::navigation::internal {

// Mean wall milliseconds of `times` calls of `f`.
inline double MillisecondsOf(const std::function<void()>& f, int times) {
  const double start = Now();
  for (int i = 0; i < times; ++i) f();
  return (Now() - start) / times;
}

// Each learner's subgoals at most: every pre-event and post-event episode
// run to max_steps.
inline long MaxLearnerDecisions(const NavEventTiming& timing, int post_episodes,
                                int max_steps) {
  return static_cast<long>(timing.max_episodes + post_episodes) * max_steps;
}

// "events (all at once: learners after mastery, ...):".
inline std::string EventTimingText(const NavEventTiming& t) {
  return "events (all at once: learners after mastery, within " +
         std::to_string(t.min_episodes) + "-" + std::to_string(t.max_episodes) +
         " episodes; the planner after " +
         core::Fixed(100 * t.route_fraction, 0) + "% of its route):";
}

// The cost line: a scan, a subgoal's `motion` ("motion" or "flight"), and
// each learner's most subgoals: every pre-event and post-event episode run
// to `max_steps`.
inline std::string CostText(double scan_ms, double motion_ms,
                            const char* motion, long max_decisions,
                            int pre_episodes, int post_episodes,
                            int max_steps) {
  return "cost, measured here: a scan " + core::Fixed(scan_ms, 2) +
         " ms, a subgoal's " + motion + " " + core::Fixed(motion_ms, 2) +
         " ms; each learner at most " + std::to_string(max_decisions) +
         " subgoals (" + std::to_string(pre_episodes) + " pre-event and " +
         std::to_string(post_episodes) + " post-event episodes of " +
         std::to_string(max_steps) + "), so at most " +
         core::Fixed(max_decisions * motion_ms / 1000, 1) +
         " s; mastery ends both phases early\n";
}

}  // namespace volohm::navigation::internal
