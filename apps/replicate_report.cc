#include "apps/replicate_report.h"

#include <cmath>
#include <future>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "experiments/replicate/replicate_report.h"

namespace volohm::apps {
namespace {

using replicate::Criterion;
using replicate::ReplicateResult;
using replicate::ReplicateSummary;

void WriteTrials(const std::string& dir, const ReplicateResult& r) {
  core::CsvTable t(
      {"agent", "trial", "seed", "mastered", "converged", "episodes", "mi_bits",
       "sampen", "greedy_converged", "greedy_episodes", "behaviour_converged",
       "behaviour_episodes", "pretrain_episodes", "event_cells", "triggers"});
  const Criterion c = r.options.criterion;
  for (const auto& trial : r.trials) {
    std::string cells;
    for (const int cell : trial.event_cells)
      cells += (cells.empty() ? "" : " ") + std::to_string(cell);
    t.AddRow(
        {trial.agent, std::to_string(trial.trial), std::to_string(trial.seed),
         std::to_string(trial.mastered), std::to_string(trial.by(c).converged),
         std::to_string(trial.by(c).episodes),
         core::FormatDouble(trial.mi_bits), core::FormatDouble(trial.sampen),
         std::to_string(trial.greedy.converged),
         std::to_string(trial.greedy.episodes),
         std::to_string(trial.behaviour.converged),
         std::to_string(trial.behaviour.episodes),
         std::to_string(trial.pretrain_episodes), cells,
         std::to_string(trial.triggers_after_event)});
  }
  t.WriteAtomically(dir + "/trials.csv");
}

// Streamed: 1000 trials of three agents are about a million rows.
void WriteEpisodes(const std::string& dir, const ReplicateResult& r) {
  core::CsvStreamWriter t(dir + "/episodes.csv",
                          {"agent", "trial", "episode", "return", "steps",
                           "epsilon", "sampen", "policy_entropy"});
  for (const auto& trial : r.trials) {
    for (const auto& e : trial.trace) {
      t.AddRow({trial.agent, trial.trial, e.episode, e.episode_return, e.steps,
                e.epsilon, e.sampen, e.policy_entropy});
    }
  }
  t.Commit();
}

// Means over trials per relative episode: return, epsilon, SampEn (finite
// values only).
std::string CurveData(const ReplicateResult& r) {
  struct Sums {
    double ret = 0, eps = 0, sampen = 0;
    int n = 0, n_sampen = 0;
  };
  std::ostringstream out;
  out << "# episode";
  for (const auto& agent : r.options.agents) {
    out << " " << agent << "_return " << agent << "_epsilon " << agent
        << "_sampen";
  }
  out << "\n";
  std::map<int, std::vector<Sums>> by_episode;
  for (const auto& trial : r.trials) {
    const size_t a = std::find(r.options.agents.begin(), r.options.agents.end(),
                               trial.agent) -
                     r.options.agents.begin();
    for (const auto& e : trial.trace) {
      auto& row = by_episode[e.episode];
      row.resize(r.options.agents.size());
      row[a].ret += e.episode_return;
      row[a].eps += e.epsilon;
      row[a].n += 1;
      if (std::isfinite(e.sampen)) {
        row[a].sampen += e.sampen;
        row[a].n_sampen += 1;
      }
    }
  }
  for (const auto& [episode, row] : by_episode) {
    out << episode;
    for (const auto& s : row) {
      if (s.n == 0) {
        out << " NaN NaN NaN";
        continue;
      }
      out << " " << s.ret / s.n << " " << s.eps / s.n << " "
          << (s.n_sampen ? core::FormatDouble(s.sampen / s.n_sampen) : "NaN");
    }
    out << "\n";
  }
  return out.str();
}

std::string KaplanMeierData(const ReplicateResult& r) {
  std::ostringstream out;
  const Criterion c = r.options.criterion;
  for (const auto& agent : r.options.agents) {
    core::CensoredSample sample;
    for (const auto* t : r.TrialsOf(agent)) {
      sample.time.push_back(t->by(c).episodes);
      sample.observed.push_back(t->by(c).converged);
    }
    const auto curve = core::KaplanMeier(sample);
    out << "# " << agent << "\n0 1\n";
    for (const auto& step : curve.steps)
      out << step.time << " " << step.survival << "\n";
    out << "\n\n";
  }
  return out.str();
}

std::vector<std::string> WritePlots(const std::string& dir,
                                    const ReplicateResult& r) {
  core::WriteFileAtomically(dir + "/curves.dat", CurveData(r));
  core::WriteFileAtomically(dir + "/kaplan_meier.dat", KaplanMeierData(r));
  const auto& agents = r.options.agents;
  // Every trial runs at least this many post-event episodes: beyond it, means
  // would be over the slow survivors only.
  const int common =
      std::min(r.options.ResolvedBudget(), r.options.min_post_episodes);
  const std::string xrange = "set xrange [" +
                             std::to_string(1 - r.options.pre_trace_episodes) +
                             ":" + std::to_string(common) + "]\n";
  std::ostringstream lc;
  lc << "set title 'Learning curve around the Om event (mean over "
     << r.options.trials
     << " trials)'\nset xlabel 'episode relative to the event'\nset ylabel "
        "'return'\n"
     << "set y2label 'epsilon'\nset ytics nomirror\nset y2tics\nset yrange "
        "[0:1.05]\n"
     << "set y2range [0:1.05]\nset grid\nset key outside right\n"
     << xrange
     << "set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lc "
        "'gray'\nplot ";
  for (size_t i = 0; i < agents.size(); ++i) {
    const int column = 2 + 3 * static_cast<int>(i);
    lc << (i ? ", " : "") << "'curves.dat' using 1:" << column
       << " with lines lw 2 lc " << i + 1 << " title '" << agents[i]
       << " return', 'curves.dat' using 1:" << column + 1
       << " axes x1y2 with lines dt 2 lc " << i + 1 << " title '" << agents[i]
       << " epsilon'";
  }

  std::ostringstream km;
  km << "set title 'Kaplan-Meier: share not yet converged ("
     << replicate::CriterionName(r.options.criterion)
     << " criterion)'\nset xlabel 'post-event episodes'\nset ylabel 'not "
        "converged'\n"
     << "set yrange [0:1.05]\nset grid\nset key top right\nplot ";
  for (size_t i = 0; i < agents.size(); ++i) {
    km << (i ? ", " : "") << "'kaplan_meier.dat' index " << i
       << " using 1:2 with steps lw 2 lc " << i + 1 << " title '" << agents[i]
       << "'";
  }

  std::ostringstream se;
  se << "set title 'Sample entropy of the last " << r.options.sampen_window
     << " actions (mean over trials)'\nset xlabel 'episode relative to the "
        "event'\n"
     << "set ylabel 'SampEn(m=" << r.options.sampen.m
     << ")'\nset grid\nset key top right\n"
     << xrange
     << "set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lc "
        "'gray'\nplot ";
  for (size_t i = 0; i < agents.size(); ++i) {
    se << (i ? ", " : "")
       << "'curves.dat' using 1:" << 4 + 3 * static_cast<int>(i)
       << " with lines lw 2 lc " << i + 1 << " title '" << agents[i] << "'";
  }
  return core::RenderGnuplots(dir, {{"learning_curve", lc.str()},
                                    {"kaplan_meier", km.str()},
                                    {"sampen", se.str()}});
}

}  // namespace

std::vector<std::string> WriteReplicateOutputs(const std::string& dir,
                                               const ReplicateResult& r,
                                               const ReplicateSummary& s) {
  core::EnsureDirectory(dir);
  // The plots need their own data only: gnuplot draws them while the rest is
  // written.
  std::future<std::vector<std::string>> rendering;
  if (r.options.keep_traces) {
    rendering =
        std::async(std::launch::async, [&] { return WritePlots(dir, r); });
  }
  core::WriteJsonAtomically(dir + "/summary.json",
                            replicate::SummaryToJson(r, s));
  WriteTrials(dir, r);
  if (r.options.keep_traces) WriteEpisodes(dir, r);
  const std::vector<std::string> plots =
      rendering.valid() ? rendering.get() : std::vector<std::string>{};
  std::ostringstream md;
  md << "# volohm replicate\n\nversion " << core::Version() << "\n\n```\n"
     << replicate::FormatReplicateReport(r, s) << "```\n\n";
  md << "Files: `summary.json` (complete, machine-readable), `trials.csv` (one "
        "row per trial), "
        "`episodes.csv` (per-episode traces around the event)";
  if (plots.empty()) {
    md << ". gnuplot was not available: the plot scripts (`*.gp`) and their "
          "data are here; "
          "render them with `gnuplot NAME.gp`.\n";
  } else {
    md << ".\n\n";
    for (const auto& p : plots) md << "![" << p << "](" << p << ")\n\n";
  }
  core::WriteFileAtomically(dir + "/report.md", md.str());
  return plots;
}

}  // namespace volohm::apps
