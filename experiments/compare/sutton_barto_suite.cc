#include "experiments/compare/sutton_barto_suite.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/check.h"
#include "core/rng.h"
#include "core/statistics.h"
#include "core/text_table.h"

namespace volohm::compare {
namespace {

int SampleAt(const std::vector<int>& samples, int step) {
  const int i = step / kSuttonBartoSample - 1;
  return i >= 0 && i < static_cast<int>(samples.size()) ? samples[i] : 0;
}

}  // namespace

nlohmann::json RunSuttonBarto(int run, const learning::SuttonBartoMaze& maze,
                              int trial, uint64_t seed,
                              const std::vector<std::string>& agents) {
  nlohmann::json controllers = nlohmann::json::object();
  for (const std::string& agent : agents) {
    const std::vector<int> cumulative = learning::RunMazeStepwise(
        maze, agent, core::DeriveSeed(seed, "sutton-barto", agent, 0));
    std::vector<int> samples;
    for (int s = kSuttonBartoSample; s <= maze.total_steps;
         s += kSuttonBartoSample) {
      samples.push_back(cumulative[s - 1]);
    }
    controllers[agent] = {{"cumulative_reward", samples}};
  }
  return {{"run", run},
          {"scenario", maze.name},
          {"trial", trial},
          {"seed", seed},
          {"controllers", controllers}};
}

SuttonBartoSummary SummarizeSuttonBarto(
    const std::vector<nlohmann::json>& lines,
    const std::vector<std::string>& agents) {
  std::vector<nlohmann::json> sorted = lines;
  std::sort(sorted.begin(), sorted.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) {
              return a["run"].get<int>() < b["run"].get<int>();
            });
  SuttonBartoSummary summary;
  summary.runs = static_cast<int>(sorted.size());
  for (const learning::SuttonBartoMaze& maze : learning::SuttonBartoMazes()) {
    SuttonBartoSummary::Maze m;
    m.maze = maze;
    for (const std::string& agent : agents) {
      MazeAgentStats s;
      s.agent = agent;
      std::vector<double> at_change;
      for (const nlohmann::json& line : sorted) {
        if (line["scenario"] != maze.name) continue;
        VOLOHM_THROW_UNLESS(
            line["controllers"].contains(agent),
            "run " << line["run"] << " has no agent '" << agent << "'");
        const auto samples = line["controllers"][agent]["cumulative_reward"]
                                 .get<std::vector<int>>();
        if (s.curve.empty()) s.curve.assign(samples.size(), 0.0);
        VOLOHM_THROW_UNLESS(
            samples.size() == s.curve.size(),
            "run " << line["run"] << " has a curve of another length");
        for (size_t i = 0; i < samples.size(); ++i) s.curve[i] += samples[i];
        s.finals.push_back(samples.empty() ? 0 : samples.back());
        at_change.push_back(SampleAt(samples, maze.change_step));
        ++s.n;
      }
      if (s.n > 0) {
        for (double& v : s.curve) v /= s.n;
        s.final_mean = core::Mean(s.finals);
        s.final_sd = s.n > 1 ? core::StandardDeviation(s.finals) : 0.0;
        s.at_change_mean = core::Mean(at_change);
      }
      m.agents.push_back(s);
    }
    for (const char* reference : {"dyna-q", "volitional"}) {
      const auto ref = std::find_if(
          m.agents.begin(), m.agents.end(),
          [&](const MazeAgentStats& s) { return s.agent == reference; });
      if (ref == m.agents.end() || ref->n == 0) continue;
      for (const MazeAgentStats& s : m.agents) {
        if (s.agent == ref->agent || s.n == 0) continue;
        // MannWhitneyU's prob_a_less with the samples swapped: P(more).
        const core::MannWhitneyResult mw =
            core::MannWhitneyU(ref->finals, s.finals);
        summary.comparisons.push_back(
            {maze.name, s.agent, ref->agent, mw.p, mw.prob_a_less});
      }
    }
    summary.mazes.push_back(m);
  }
  return summary;
}

nlohmann::json SuttonBartoSummaryToJson(const SuttonBartoSummary& summary) {
  nlohmann::json mazes = nlohmann::json::object();
  for (const auto& m : summary.mazes) {
    nlohmann::json agents = nlohmann::json::object();
    for (const MazeAgentStats& s : m.agents) {
      agents[s.agent] = {
          {"n", s.n},
          {"final_reward", {{"mean", s.final_mean}, {"sd", s.final_sd}}},
          {"reward_at_change", {{"mean", s.at_change_mean}}}};
    }
    mazes[m.maze.name] = {{"change_step", m.maze.change_step},
                          {"total_steps", m.maze.total_steps},
                          {"controllers", agents}};
  }
  nlohmann::json comparisons = nlohmann::json::array();
  for (const MazeComparison& c : summary.comparisons) {
    comparisons.push_back({{"maze", c.maze},
                           {"controller", c.agent},
                           {"against", c.against},
                           {"mann_whitney_p", c.mann_whitney_p},
                           {"probability_of_more", c.probability_of_more}});
  }
  return {{"suite", "sutton-barto"},
          {"runs", summary.runs},
          {"mazes", mazes},
          {"comparisons", comparisons}};
}

std::string FormatSuttonBartoReport(const SuttonBartoSummary& summary) {
  std::ostringstream out;
  out << "suite sutton-barto: " << summary.runs << " run(s)\n";
  for (const auto& m : summary.mazes) {
    out << "\n"
        << m.maze.name << " maze: the walls change after " << m.maze.change_step
        << " of " << m.maze.total_steps
        << " steps; cumulative reward (goals reached)\n";
    core::TextTable table({"agent", "n", "at the change", "at the end", "SD"});
    for (const MazeAgentStats& s : m.agents) {
      table.AddRow({s.agent, std::to_string(s.n),
                    core::Fixed(s.at_change_mean, 1),
                    core::Fixed(s.final_mean, 1), core::Fixed(s.final_sd, 1)});
    }
    out << table.Render();
  }
  if (!summary.comparisons.empty()) {
    out << "\n";
    core::TextTable pairs(
        {"maze", "agent", "against", "Mann-Whitney p", "P(more reward)"});
    for (const MazeComparison& c : summary.comparisons) {
      pairs.AddRow({c.maze, c.agent, c.against,
                    core::FormatPValue(c.mann_whitney_p),
                    core::Fixed(c.probability_of_more, 2)});
    }
    out << pairs.Render();
  }
  return out.str();
}

}  // namespace volohm::compare
