#include "experiments/replicate/replicate_report.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/text_table.h"

namespace volohm::replicate {
namespace {

std::string F(double v, int d = 2) { return core::Fixed(v, d); }

const PaperFigures::Row* PaperRow(const std::string& agent) {
  for (const auto& row : PaperFigures::Rows()) {
    if (agent == row.agent) return &row;
  }
  return nullptr;
}

std::string Describe(const ReplicateResult& r) {
  const auto& o = r.options;
  std::ostringstream s;
  s << "FrozenLake " << o.map << (o.slippery ? " slippery" : " deterministic")
    << ", " << ProtocolName(o.protocol) << " protocol (ties "
    << core::NameOf(o.ResolvedLearner().tie_break, learning::TieBreakNames())
    << ", terminals "
    << (o.ResolvedLearner().mask_terminals ? "masked" : "not masked")
    << ", budget " << o.ResolvedBudget() << "), " << o.trials
    << " trials per agent, seed " << o.seed << "\nOm event: ";
  if (o.event.automatic) {
    s << "auto (a cell on each agent's greedy route)";
  } else {
    for (size_t i = 0; i < o.event.cells.size(); ++i) {
      s << (i ? ", " : "") << "state " << o.event.cells[i] << " "
        << r.map.CellOf(o.event.cells[i]);
    }
    s << " becomes a hole";
  }
  return s.str();
}

// Whether the episodes table carries the paper's columns.
enum class PaperColumns { kShown, kLeftOut };

std::string EpisodesTable(const ReplicateSummary& s, Criterion c,
                          PaperColumns paper) {
  const bool with_paper = paper == PaperColumns::kShown;
  std::vector<std::string> header = {
      "agent", "trials", "not mastered", "converged", "censored", "mean",
      "SD",    "median", "IQM [95% CI]", "MI bits",   "SampEn"};
  if (with_paper) {
    for (const char* h : {"| paper mean", "paper SD", "paper MI"})
      header.push_back(h);
  }
  core::TextTable table(header);
  for (const auto& a : s.agents) {
    const auto& e = a.by(c);
    std::vector<std::string> row = {a.name,
                                    std::to_string(a.n),
                                    std::to_string(a.n - a.mastered),
                                    std::to_string(e.converged),
                                    std::to_string(e.censored),
                                    F(e.mean),
                                    F(e.sd),
                                    F(e.median, 1),
                                    F(e.iqm, 1) + " [" + F(e.iqm_ci95.low, 1) +
                                        ", " + F(e.iqm_ci95.high, 1) + "]",
                                    F(a.mi_bits.mean, 3),
                                    F(a.sampen.mean, 3)};
    if (with_paper) {
      const auto* p = PaperRow(a.name);
      row.push_back(p ? "| " + F(p->mean) : "| -");
      row.push_back(p ? F(p->sd) : "-");
      row.push_back(p ? F(p->mi) : "-");
    }
    table.AddRow(row);
  }
  return table.Render();
}

std::string ComparisonTable(const ReplicateSummary& s, Criterion c) {
  core::TextTable table({"volitional vs", "Student t(df)", "p", "Welch t(df)",
                         "p", "Cohen's d", "Mann-Whitney p", "P(vol fewer)",
                         "log-rank p"});
  for (const auto& cmp : s.comparisons) {
    if (cmp.criterion != c) continue;
    table.AddRow({cmp.b, F(cmp.student.t) + " (" + F(cmp.student.df, 0) + ")",
                  core::FormatPValue(cmp.student.p),
                  F(cmp.welch.t) + " (" + F(cmp.welch.df, 1) + ")",
                  core::FormatPValue(cmp.welch.p), F(cmp.cohens_d),
                  core::FormatPValue(cmp.mann_whitney.p),
                  F(cmp.mann_whitney.prob_a_less),
                  core::FormatPValue(cmp.logrank.p)});
  }
  return table.Render();
}

Criterion Other(Criterion c) {
  return c == Criterion::kGreedy ? Criterion::kBehaviour : Criterion::kGreedy;
}

}  // namespace

std::string FormatReplicateReport(const ReplicateResult& r,
                                  const ReplicateSummary& s) {
  const Criterion c = r.options.criterion;
  std::ostringstream out;
  out << Describe(r) << "\n\n";
  out << "Post-event episodes to convergence, " << CriterionName(c)
      << " criterion (headline; censored runs count at the budget; trials "
         "that never mastered the map before the event enter no figure)\n"
      << EpisodesTable(s, c, PaperColumns::kShown) << "\n";
  out << "The same trials, " << CriterionName(Other(c)) << " criterion\n"
      << EpisodesTable(s, Other(c), PaperColumns::kLeftOut) << "\n";
  if (!s.comparisons.empty()) {
    out << "Comparisons, " << CriterionName(c)
        << " criterion: t and d of volitional minus the other agent "
           "(negative: volitional needs fewer episodes)\n"
        << ComparisonTable(s, c) << "\n";
  }
  out << "Paper claims (paper: 50 trials per agent; t(98) = 15.98, d = 3.18, "
         "fixed minus volitional). A claim that one agent needs fewer "
         "episodes holds only when Mann-Whitney and log-rank both say so at "
         "p < 0.05\n";
  for (const auto& claim : s.claims) {
    out << "  [" << VerdictName(claim.verdict) << "] " << claim.statement
        << "\n      measured: " << claim.measured << "\n";
  }
  int supported = 0, refuted = 0;
  for (const auto& claim : s.claims) {
    supported += claim.verdict == Verdict::kSupported;
    refuted += claim.verdict == Verdict::kNotSupported;
  }
  out << "This run supports " << supported
      << " of the paper's claims and does not support " << refuted << "; "
      << s.claims.size() - supported - refuted << " cannot be tested.\n";
  const double steps = static_cast<double>(r.TotalSteps());
  out << "Ran " << r.trials.size() << " trials (" << F(steps / 1e6, 2)
      << " M environment steps) in " << F(r.wall_seconds, 3) << " s on "
      << r.options.threads << " thread(s), "
      << F(steps / r.wall_seconds / 1e6, 1)
      << " M steps/s with every check and metric.\n";
  return out.str();
}

}  // namespace volohm::replicate
