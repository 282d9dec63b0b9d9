#include "apps/compare_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/gnuplot.h"
#include "core/json_file.h"
#include "core/statistics.h"
#include "core/version.h"
#include "experiments/compare/compare_sweep.h"

namespace volohm::apps {
namespace {

// The earliest time the log-time axes show: a tenth of the smallest
// positive time, or 0.01 s.
double FirstTime(const compare::CompareSummary& summary) {
  double first = INFINITY;
  for (const compare::ControllerStats& s : summary.controllers) {
    for (const double t : s.time_values) {
      if (t > 0) first = std::min(first, t);
    }
  }
  return std::isfinite(first) ? first / 10 : 0.01;
}

// Two gnuplot data blocks per controller: the Kaplan-Meier steps from
// (`first`, 1), then its censored runs at their censoring times (marks).
std::string KaplanMeierData(const compare::CompareSummary& summary,
                            double first) {
  std::ostringstream dat;
  for (const compare::ControllerStats& s : summary.controllers) {
    dat << "# " << s.name << "\n" << first << " 1\n";
    std::vector<core::SurvivalStep> steps;
    if (!s.times.time.empty()) steps = core::KaplanMeier(s.times).steps;
    for (const core::SurvivalStep& step : steps) {
      dat << std::max(step.time, first) << " " << step.survival << "\n";
    }
    dat << "\n\n# " << s.name << ", censored\n";
    bool any = false;
    for (const core::SurvivalStep& step : steps) {
      if (step.censored == 0) continue;
      dat << std::max(step.time, first) << " " << step.survival << "\n";
      any = true;
    }
    if (!any) dat << "NaN NaN\n";  // an empty block would end the file
    dat << "\n\n";
  }
  return dat.str();
}

// One block per controller: its times, censored ones at their censoring
// time (NaN when it has none).
std::string BoxData(const compare::CompareSummary& summary, double first) {
  std::ostringstream dat;
  for (const auto& s : summary.controllers) {
    dat << "# " << s.name << "\n";
    for (const double t : s.time_values) dat << std::max(t, first) << "\n";
    if (s.time_values.empty()) dat << "NaN\n";
    dat << "\n\n";
  }
  return dat.str();
}

// summary.json: a suite's summary, with the command, the sweep's config and
// the version.
void WriteSummaryJson(const std::string& dir, nlohmann::json summary,
                      const nlohmann::json& config) {
  core::WriteJsonAtomically(
      dir + "/summary.json",
      compare::SweepSummaryJson(std::move(summary), config));
}

}  // namespace

std::vector<std::string> WriteCompareOutputs(
    const std::string& dir, const compare::CompareSummary& summary,
    const nlohmann::json& config) {
  std::vector<std::string> written;
  WriteSummaryJson(dir, compare::CompareSummaryToJson(summary), config);
  written.push_back("summary.json");

  const double first = FirstTime(summary);
  core::WriteFileAtomically(dir + "/recovery_km.dat",
                            KaplanMeierData(summary, first));
  std::ostringstream km;
  km << "set title 'Runs not yet recovered after the change (" << summary.runs
     << " runs)'\n"
     << "set xlabel 'simulated time since the change (s, log scale)'\n"
        "set ylabel 'share of runs not recovered'\nset yrange [0:1.05]\n"
        "set logscale x\nset xrange ["
     << first << ":*]\nset key outside right\nset grid\nplot ";
  for (size_t i = 0; i < summary.controllers.size(); ++i) {
    km << (i ? ", " : "") << "'recovery_km.dat' index " << 2 * i
       << " using 1:2 with steps lw 2 lc " << i + 1 << " title '"
       << summary.controllers[i].name << "', 'recovery_km.dat' index "
       << 2 * i + 1 << " using 1:2 with points pt 2 ps 1.5 lc " << i + 1
       << " notitle";
  }
  km << ", NaN with points pt 2 ps 1.5 lc 'black' title 'censored (did not "
        "recover)'";
  const bool km_png = core::RenderGnuplot(dir, "recovery_km", km.str() + "\n");

  core::WriteFileAtomically(dir + "/recovery_box.dat", BoxData(summary, first));
  std::ostringstream box;
  const size_t n = summary.controllers.size();
  box << "set title 'Time to recover (runs that did not recover at the time "
         "they ran)'\nset ylabel 'simulated seconds after the change (log "
         "scale)'\nset logscale y\nset style data boxplot\n"
         "set style boxplot outliers pointtype 7\nset style fill solid 0.3\n"
         "set key off\nset grid y\nset xrange [0.5:"
      << n + 0.5 << "]\nset xtics (";
  for (size_t i = 0; i < n; ++i) {
    box << (i ? ", " : "") << "'" << summary.controllers[i].name << "' "
        << i + 1;
  }
  box << ")\nplot ";
  for (size_t i = 0; i < n; ++i) {
    box << (i ? ", " : "") << "'recovery_box.dat' index " << i << " using ("
        << i + 1 << "):1 lc " << i + 1;
  }
  const bool box_png =
      core::RenderGnuplot(dir, "recovery_box", box.str() + "\n");

  std::ostringstream md;
  md << "# volohm compare\n\nversion " << core::Version() << "\n\n```\n"
     << compare::FormatCompareReport(summary)
     << "```\n\nFiles: `summary.json`, `runs.jsonl` (one line per run), "
        "`manifest.json` (what the sweep is, for --resume and --merge)";
  if (km_png) {
    md << ", `recovery_km.png` (share of runs not yet recovered against "
          "simulated time after the change, log scale; crosses mark runs "
          "that did not recover)";
    written.push_back("recovery_km.png");
  }
  if (box_png) {
    md << ", `recovery_box.png` (time to recover; runs that did not recover "
          "at the time they ran)";
    written.push_back("recovery_box.png");
  }
  if (!km_png || !box_png) {
    md << "; the plots' gnuplot scripts (`*.gp`) and data are beside them "
          "(gnuplot is not installed or failed)";
  }
  md << ".\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
  written.push_back("report.md");
  return written;
}

std::vector<std::string> WriteSuttonBartoOutputs(
    const std::string& dir, const compare::SuttonBartoSummary& summary,
    const nlohmann::json& config) {
  std::vector<std::string> written;
  WriteSummaryJson(dir, compare::SuttonBartoSummaryToJson(summary), config);
  written.push_back("summary.json");
  std::ostringstream md;
  md << "# volohm compare --suite sutton-barto\n\nversion " << core::Version()
     << "\n\n```\n"
     << compare::FormatSuttonBartoReport(summary)
     << "```\n\nFiles: `summary.json`, `runs.jsonl` (each run's cumulative "
        "reward every "
     << compare::kSuttonBartoSample
     << " steps), `manifest.json`, and per maze `cumulative_MAZE.png` (mean "
        "cumulative reward against steps; the dashed line is the change).\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
  written.push_back("report.md");
  for (const auto& m : summary.mazes) {
    const std::string name = "cumulative_" + m.maze.name;
    std::ostringstream dat;
    for (const compare::MazeAgentStats& s : m.agents) {
      dat << "# " << s.agent << "\n0 0\n";
      for (size_t i = 0; i < s.curve.size(); ++i) {
        dat << (i + 1) * compare::kSuttonBartoSample << " " << s.curve[i]
            << "\n";
      }
      dat << "\n\n";
    }
    core::WriteFileAtomically(dir + "/" + name + ".dat", dat.str());
    std::ostringstream gp;
    gp << "set title '" << m.maze.name << " maze: the walls change at step "
       << m.maze.change_step << "'\nset xlabel 'time steps'\n"
       << "set ylabel 'cumulative reward (mean over runs)'\n"
       << "set key left top\nset grid\n"
       << "set arrow from " << m.maze.change_step << ", graph 0 to "
       << m.maze.change_step << ", graph 1 nohead dashtype 2\nplot ";
    for (size_t i = 0; i < m.agents.size(); ++i) {
      gp << (i ? ", " : "") << "'" << name << ".dat' index " << i
         << " using 1:2 with lines lw 2 lc " << i + 1 << " title '"
         << m.agents[i].agent << "'";
    }
    if (core::RenderGnuplot(dir, name, gp.str() + "\n")) {
      written.push_back(name + ".png");
    }
  }
  return written;
}

}  // namespace volohm::apps
