// The `sutton-barto` suite of `volohm compare`: Sutton and Barto's blocking
// and shortcut mazes (2nd ed., examples 8.2 and 8.3, figures 8.4 and 8.5),
// run step-wise as in the book: one long run of steps, the agent back at
// the start after each goal, cumulative reward (goals reached) counted per
// step. The blocking maze's gap moves from the right end of the wall to the
// left after 1000 of 3000 steps; the shortcut maze opens a second gap at the
// right end after 3000 of 6000. At the change every agent is told of an Om
// event (as a world model would report it): only the volitional rule reacts.
//
// Settings (the book does not give them for these figures): alpha 1 (the
// mazes are deterministic), gamma 0.95, epsilon 0.1, Dyna n = 10 and
// kappa = 1e-4 in the blocking maze, n = 50 and kappa = 1e-3 in the
// shortcut maze; volitional: spike 1, floor 0.1, x0.95 per episode.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/grid.h"
#include "core/statistics.h"
#include "learning/agent_factory.h"

namespace volohm::learning {

struct SuttonBartoMaze {
  std::string name;  // "blocking", "shortcut"
  std::vector<std::string> before, after;
  core::Cell start, goal;
  int change_step = 0;
  int total_steps = 0;
  AgentConfig agent;
};

std::vector<SuttonBartoMaze> SuttonBartoMazes();
// fixed (Q-learning with epsilon 0.1), dyna-q, dyna-q-plus, volitional.
std::string SuttonBartoDefaultAgents();

// Cumulative reward after each of the maze's steps.
std::vector<int> RunMazeStepwise(const SuttonBartoMaze& maze,
                                 const std::string& agent, uint64_t seed);

// Every `kSuttonBartoSample` steps, the cumulative reward: what a run line
// keeps.
constexpr int kSuttonBartoSample = 10;

// One run: every agent on one maze with one seed; a runs.jsonl line.
nlohmann::json RunSuttonBarto(int run, const SuttonBartoMaze& maze, int trial,
                              uint64_t seed,
                              const std::vector<std::string>& agents);

struct MazeAgentStats {
  std::string agent;
  int n = 0;
  double final_mean = NAN;
  double final_sd = NAN;
  double at_change_mean = NAN;
  std::vector<double> curve;  // mean cumulative reward per sample
  std::vector<double> finals;
};

struct MazeComparison {
  std::string maze, agent, against;
  double mann_whitney_p = NAN;
  double probability_of_more = NAN;  // P(agent ends with more reward)
};

struct SuttonBartoSummary {
  int runs = 0;
  struct Maze {
    SuttonBartoMaze maze;
    std::vector<MazeAgentStats> agents;
  };
  std::vector<Maze> mazes;
  // Each agent against dyna-q and against volitional, per maze.
  std::vector<MazeComparison> comparisons;
};

// `lines` in any order. Throws InputError on a line without an agent.
SuttonBartoSummary SummarizeSuttonBarto(
    const std::vector<nlohmann::json>& lines,
    const std::vector<std::string>& agents);
nlohmann::json SuttonBartoSummaryToJson(const SuttonBartoSummary& summary);
std::string FormatSuttonBartoReport(const SuttonBartoSummary& summary);

}  // namespace volohm::learning
