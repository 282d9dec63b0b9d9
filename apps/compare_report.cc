#include "apps/compare_report.h"

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/gnuplot.h"
#include "core/json_file.h"
#include "core/statistics.h"
#include "core/version.h"

namespace volohm::apps {
namespace {

// One gnuplot data block per controller: the Kaplan-Meier steps, starting
// at (0, 1).
std::string KaplanMeierData(const compare::CompareSummary& summary) {
  std::ostringstream dat;
  for (const compare::ControllerStats& s : summary.controllers) {
    dat << "# " << s.name << "\n0 1\n";
    if (!s.times.time.empty()) {
      for (const core::SurvivalStep& step : core::KaplanMeier(s.times).steps) {
        dat << step.time << " " << step.survival << "\n";
      }
    }
    dat << "\n\n";
  }
  return dat.str();
}

// One column per controller, its times (censored ones at their censoring
// time); missing cells are NaN.
std::string BoxData(const compare::CompareSummary& summary) {
  size_t rows = 0;
  for (const auto& s : summary.controllers) {
    rows = std::max(rows, s.time_values.size());
  }
  std::ostringstream dat;
  for (size_t i = 0; i < rows; ++i) {
    for (const auto& s : summary.controllers) {
      dat << (i < s.time_values.size() ? std::to_string(s.time_values[i])
                                       : std::string("NaN"))
          << " ";
    }
    dat << "\n";
  }
  return dat.str();
}

// summary.json: a suite's summary, with the command, the sweep's config and
// the version.
void WriteSummaryJson(const std::string& dir, nlohmann::json summary,
                      const nlohmann::json& config) {
  summary["command"] = "compare";
  summary["config"] = config;
  summary["schema"] = core::kOutputSchema;
  summary["version"] = core::Version();
  core::WriteJsonAtomically(dir + "/summary.json", summary);
}

}  // namespace

std::vector<std::string> WriteCompareOutputs(
    const std::string& dir, const compare::CompareSummary& summary,
    const nlohmann::json& config) {
  std::vector<std::string> written;
  WriteSummaryJson(dir, compare::CompareSummaryToJson(summary), config);
  written.push_back("summary.json");

  std::ostringstream md;
  md << "# volohm compare\n\nversion " << core::Version() << "\n\n```\n"
     << compare::FormatCompareReport(summary)
     << "```\n\nFiles: `summary.json`, `runs.jsonl` (one line per run), "
        "`manifest.json` (what the sweep is, for --resume and --merge), "
        "`recovery_km.png` (share of runs not yet recovered against "
        "simulated time after the change), `recovery_box.png` (time to "
        "recover; runs that did not recover at the time they ran).\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
  written.push_back("report.md");

  core::WriteFileAtomically(dir + "/recovery_km.dat", KaplanMeierData(summary));
  std::ostringstream km;
  km << "set title 'Kaplan-Meier: runs not yet recovered'\n"
        "set xlabel 'simulated seconds after the change'\n"
        "set ylabel 'share not recovered'\nset yrange [0:1.05]\n"
        "set key outside right\nset grid\nplot ";
  for (size_t i = 0; i < summary.controllers.size(); ++i) {
    km << (i ? ", " : "") << "'recovery_km.dat' index " << i
       << " using 1:2 with steps lw 2 lc " << i + 1 << " title '"
       << summary.controllers[i].name << "'";
  }
  if (core::RenderGnuplot(dir, "recovery_km", km.str() + "\n")) {
    written.push_back("recovery_km.png");
  }

  core::WriteFileAtomically(dir + "/recovery_box.dat", BoxData(summary));
  std::ostringstream box;
  box << "set title 'time to recover'\nset ylabel 'simulated seconds'\n"
         "set style data boxplot\nset style boxplot nooutliers\n"
         "set style fill solid 0.3\nset key off\nset grid y\nset xtics (";
  for (size_t i = 0; i < summary.controllers.size(); ++i) {
    box << (i ? ", " : "") << "'" << summary.controllers[i].name << "' "
        << i + 1;
  }
  box << ")\nplot ";
  for (size_t i = 0; i < summary.controllers.size(); ++i) {
    box << (i ? ", " : "") << "'recovery_box.dat' using (" << i + 1
        << "):" << i + 1 << " lc " << i + 1;
  }
  if (core::RenderGnuplot(dir, "recovery_box", box.str() + "\n")) {
    written.push_back("recovery_box.png");
  }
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
