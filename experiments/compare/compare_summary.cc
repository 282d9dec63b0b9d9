#include "experiments/compare/compare_summary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/json_file.h"
#include "core/rng.h"
#include "core/text_table.h"

namespace volohm::compare {
namespace {

constexpr int kResamples = 2000;

const ControllerOutcome* Find(const RunRecord& r, const std::string& name) {
  for (const ControllerOutcome& o : r.controllers) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

ControllerStats StatsOf(const navigation::NavController& controller,
                        const std::vector<RunRecord>& records, uint64_t seed) {
  ControllerStats s;
  s.name = controller.name;
  s.learner = controller.kind != navigation::NavControllerKind::kPlanner;
  std::vector<double> episodes, hazards, ratios, compute;
  for (const RunRecord& r : records) {
    const ControllerOutcome* o = Find(r, controller.name);
    VOLOHM_THROW_UNLESS(o != nullptr, "run " << r.run.index << " ("
                                             << r.scenario_id
                                             << ") has no controller '"
                                             << controller.name << "'");
    ++s.n;
    s.recovered += o->recovered;
    const double time = o->recovered ? o->recovery_time : o->post_time;
    if (std::isfinite(time)) {
      s.time_values.push_back(time);
      s.times.time.push_back(time);
      s.times.observed.push_back(o->recovered);
    }
    if (s.learner) {
      episodes.push_back(o->recovered ? o->recovery_episodes
                                      : o->episode_budget + 1);
    }
    hazards.push_back(o->hazards);
    if (o->recovered && o->optimal_length > 0) {
      ratios.push_back(o->path_length / o->optimal_length);
    }
    compute.push_back(o->compute_ms);
  }
  if (!s.time_values.empty()) {
    s.time_median = core::Median(s.time_values);
    s.time_iqm = core::InterquartileMean(s.time_values);
    core::Rng rng(core::DeriveSeed(seed, "compare-ci", controller.name, 0));
    s.time_iqm_ci95 = core::BootstrapCi(
        s.time_values, core::InterquartileMeanOfSorted, kResamples, 0.95, rng);
  }
  if (!episodes.empty()) {
    s.episodes_median = core::Median(episodes);
    s.episodes_iqm = core::InterquartileMean(episodes);
  }
  if (!hazards.empty()) s.hazards_mean = core::Mean(hazards);
  if (!ratios.empty()) s.path_ratio_median = core::Median(ratios);
  if (!compute.empty()) s.compute_ms_median = core::Median(compute);
  return s;
}

ControllerComparison Compare(const ControllerStats& a,
                             const ControllerStats& b) {
  ControllerComparison c;
  c.controller = a.name;
  c.against = b.name;
  if (a.time_values.empty() || b.time_values.empty()) return c;
  const core::MannWhitneyResult mw =
      core::MannWhitneyU(a.time_values, b.time_values);
  c.mann_whitney_p = mw.p;
  c.probability_of_improvement = mw.prob_a_less;
  c.log_rank_p = core::LogRankTest(a.times, b.times).p;
  return c;
}

}  // namespace

CompareSummary SummarizeCompare(
    const std::string& suite,
    const std::vector<navigation::NavController>& controllers,
    std::vector<RunRecord> records, uint64_t seed) {
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) {
              return a.run.index < b.run.index;
            });
  CompareSummary summary;
  summary.suite = suite;
  summary.runs = static_cast<int>(records.size());
  for (const navigation::NavController& c : controllers) {
    summary.controllers.push_back(StatsOf(c, records, seed));
  }
  for (const char* reference : {"volitional", "planner"}) {
    const auto ref = std::find_if(
        summary.controllers.begin(), summary.controllers.end(),
        [&](const ControllerStats& s) { return s.name == reference; });
    if (ref == summary.controllers.end()) continue;
    for (const ControllerStats& s : summary.controllers) {
      if (s.name == ref->name) continue;
      summary.comparisons.push_back(Compare(s, *ref));
    }
  }
  return summary;
}

nlohmann::json CompareSummaryToJson(const CompareSummary& summary) {
  nlohmann::json controllers = nlohmann::json::object();
  for (const ControllerStats& s : summary.controllers) {
    nlohmann::json c = {
        {"n", s.n},
        {"recovered", s.recovered},
        {"recovery_time",
         {{"median", core::JsonNumber(s.time_median)},
          {"iqm", core::JsonNumber(s.time_iqm)},
          {"ci95",
           std::isfinite(s.time_iqm)
               ? nlohmann::json{s.time_iqm_ci95.low, s.time_iqm_ci95.high}
               : nlohmann::json()}}},
        {"hazards", {{"mean", core::JsonNumber(s.hazards_mean)}}},
        {"path_ratio", {{"median", core::JsonNumber(s.path_ratio_median)}}},
        {"compute_ms", {{"median", core::JsonNumber(s.compute_ms_median)}}}};
    c["recovery_episodes"] =
        s.learner
            ? nlohmann::json{{"median", core::JsonNumber(s.episodes_median)},
                             {"iqm", core::JsonNumber(s.episodes_iqm)}}
            : nlohmann::json();
    controllers[s.name] = c;
  }
  nlohmann::json comparisons = nlohmann::json::array();
  for (const ControllerComparison& c : summary.comparisons) {
    comparisons.push_back(
        {{"controller", c.controller},
         {"against", c.against},
         {"mann_whitney_p", core::JsonNumber(c.mann_whitney_p)},
         {"probability_of_improvement",
          core::JsonNumber(c.probability_of_improvement)},
         {"log_rank_p", core::JsonNumber(c.log_rank_p)}});
  }
  return {{"suite", summary.suite},
          {"runs", summary.runs},
          {"controllers", controllers},
          {"comparisons", comparisons}};
}

std::string FormatCompareReport(const CompareSummary& summary) {
  std::ostringstream out;
  out << "suite " << summary.suite << ": " << summary.runs << " run(s)\n\n";
  core::TextTable table({"controller", "recovered", "median s", "IQM s",
                         "IQM 95% CI", "episodes", "hazards", "path/opt",
                         "compute ms"});
  for (const ControllerStats& s : summary.controllers) {
    const std::string share =
        std::to_string(s.recovered) + "/" + std::to_string(s.n);
    const std::string ci = std::isfinite(s.time_iqm)
                               ? "[" + core::Fixed(s.time_iqm_ci95.low, 1) +
                                     ", " +
                                     core::Fixed(s.time_iqm_ci95.high, 1) + "]"
                               : "-";
    table.AddRow({s.name, share, core::Fixed(s.time_median, 1),
                  core::Fixed(s.time_iqm, 1), ci,
                  s.learner ? core::Fixed(s.episodes_median, 1) : "-",
                  core::Fixed(s.hazards_mean, 2),
                  core::Fixed(s.path_ratio_median, 3),
                  core::Fixed(s.compute_ms_median, 0)});
  }
  out << table.Render();
  if (!summary.comparisons.empty()) {
    out << "\n";
    core::TextTable pairs(
        {"controller", "against", "Mann-Whitney p", "P(sooner)", "log-rank p"});
    for (const ControllerComparison& c : summary.comparisons) {
      pairs.AddRow({c.controller, c.against,
                    core::FormatPValue(c.mann_whitney_p),
                    core::Fixed(c.probability_of_improvement, 2),
                    core::FormatPValue(c.log_rank_p)});
    }
    out << pairs.Render();
  }
  out << "\nTimes are simulated seconds from the change to recovery; a run "
         "that did not recover counts at the time it ran (a lower bound), "
         "except in the log-rank test, where it is censored. Episodes: "
         "learners, censored at the budget + 1.\n";
  return out.str();
}

}  // namespace volohm::compare
