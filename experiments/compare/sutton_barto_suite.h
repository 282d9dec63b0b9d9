// The `sutton-barto` suite of `volohm compare`: every agent on Sutton and
// Barto's blocking and shortcut mazes (learning/sutton_barto.h), run
// step-wise, one runs.jsonl line per maze and seed, and the cumulative-reward
// summary over those lines.
#pragma once

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "learning/sutton_barto.h"

namespace volohm::compare {

// Every `kSuttonBartoSample` steps, the cumulative reward: what a run line
// keeps.
constexpr int kSuttonBartoSample = 10;

// One run: every agent on one maze with one seed; a runs.jsonl line.
nlohmann::json RunSuttonBarto(int run, const learning::SuttonBartoMaze& maze,
                              int trial, uint64_t seed,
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
    learning::SuttonBartoMaze maze;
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

}  // namespace volohm::compare
