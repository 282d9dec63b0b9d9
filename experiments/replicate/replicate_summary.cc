#include "experiments/replicate/replicate_summary.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/json_file.h"
#include "core/parallel.h"
#include "core/text_table.h"
#include "core/version.h"

namespace volohm::replicate {
namespace {

constexpr double kAlpha = 0.05;

core::CensoredSample CensoredOf(const std::vector<const TrialResult*>& trials,
                                Criterion c) {
  core::CensoredSample sample;
  for (const auto* t : trials) {
    sample.time.push_back(t->by(c).episodes);
    sample.observed.push_back(t->by(c).converged);
  }
  return sample;
}

// The trials that mastered the map before the event: a trial that never did
// cannot re-converge, and enters no figure of the episodes (reported apart).
std::vector<const TrialResult*> Mastered(
    const std::vector<const TrialResult*>& trials) {
  std::vector<const TrialResult*> mastered;
  for (const auto* t : trials) {
    if (t->mastered) mastered.push_back(t);
  }
  return mastered;
}

MeanSd SummarizeFinite(const std::vector<double>& values) {
  std::vector<double> finite;
  for (const double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  MeanSd out;
  out.n = static_cast<int>(finite.size());
  out.mean = finite.empty() ? std::numeric_limits<double>::quiet_NaN()
                            : core::Mean(finite);
  out.sd = finite.size() < 2 ? std::numeric_limits<double>::quiet_NaN()
                             : core::StandardDeviation(finite, 1);
  return out;
}

}  // namespace

EpisodesSummary SummarizeEpisodeCounts(const core::CensoredSample& sample,
                                       int resamples, core::Rng& rng) {
  EpisodesSummary s;
  const std::vector<double>& x = sample.time;
  s.n = static_cast<int>(x.size());
  for (const bool o : sample.observed) s.converged += o ? 1 : 0;
  s.censored = s.n - s.converged;
  if (x.empty()) {  // no trial mastered the map: nothing to summarise
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.sd = s.median = s.iqm = s.km_median = nan;
    s.iqm_ci95 = {nan, nan};
    return s;
  }
  s.mean = core::Mean(x);
  s.sd = x.size() > 1 ? core::StandardDeviation(x, 1)
                      : std::numeric_limits<double>::quiet_NaN();
  s.median = core::Median(x);
  s.iqm = core::InterquartileMean(x);
  s.iqm_ci95 = core::BootstrapCi(
      x,
      [](const std::vector<double>& sorted) {
        return core::InterquartileMeanOfSorted(sorted);
      },
      resamples, 0.95, rng);
  s.km_median = core::KaplanMeier(sample).median;
  return s;
}

Comparison CompareEpisodeCounts(const core::CensoredSample& a,
                                const core::CensoredSample& b) {
  Comparison cmp;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (a.time.size() >= 2 && b.time.size() >= 2) {
    cmp.student = core::StudentTTest(a.time, b.time);
    cmp.welch = core::WelchTTest(a.time, b.time);
    cmp.cohens_d = core::CohensD(a.time, b.time);
  } else {
    cmp.student = cmp.welch = {nan, nan, nan};
    cmp.cohens_d = nan;
  }
  cmp.mi_welch = {nan, nan, nan};
  if (a.time.empty() || b.time.empty()) {
    cmp.mann_whitney = {nan, nan, nan, nan};
    cmp.logrank = {nan, nan, nan, nan};
    return cmp;
  }
  cmp.mann_whitney = core::MannWhitneyU(a.time, b.time);
  cmp.logrank = core::LogRankTest(a, b);
  return cmp;
}

namespace {

EpisodesSummary SummarizeEpisodes(const std::vector<const TrialResult*>& trials,
                                  Criterion c, const ReplicateOptions& options,
                                  const std::string& agent) {
  core::Rng rng(core::DeriveSeed(
      options.seed, std::string("bootstrap-") + CriterionName(c), agent, 0));
  return SummarizeEpisodeCounts(CensoredOf(trials, c),
                                options.bootstrap_resamples, rng);
}

}  // namespace

Comparison CompareAgents(const ReplicateResult& result, const std::string& a,
                         const std::string& b, Criterion c) {
  const auto ta = Mastered(result.TrialsOf(a)),
             tb = Mastered(result.TrialsOf(b));
  Comparison cmp = CompareEpisodeCounts(CensoredOf(ta, c), CensoredOf(tb, c));
  cmp.a = a;
  cmp.b = b;
  cmp.criterion = c;
  if (ta.size() >= 2 && tb.size() >= 2) {
    std::vector<double> mia, mib;
    for (const auto* t : ta) mia.push_back(t->mi_bits);
    for (const auto* t : tb) mib.push_back(t->mi_bits);
    cmp.mi_welch = core::WelchTTest(mia, mib);
  }
  return cmp;
}

namespace {

std::string Format(double v, int decimals = 2) {
  return core::Fixed(v, decimals);
}

// The rule for a claim that agent a needs fewer episodes than b (README,
// "How a claim is judged"): both location tests agree, at kAlpha. Mann-Whitney
// finds a's counts lower (P(a fewer) > 0.5) and the log-rank test finds a
// converging sooner (more of its trials converge than expected). A difference
// of means alone is not enough: one slow tail moves a mean, not a median.
bool NeedsFewer(const Comparison& c) {
  return c.mann_whitney.p < kAlpha && c.mann_whitney.prob_a_less > 0.5 &&
         c.logrank.p < kAlpha && c.logrank.observed_a > c.logrank.expected_a;
}

std::vector<Claim> JudgeClaims(const ReplicateResult& result,
                               const ReplicateSummary& s) {
  const Criterion c = result.options.criterion;
  const std::string label =
      std::string(" (") + CriterionName(c) + " criterion)";
  std::vector<Claim> claims;
  const AgentSummary* vol = s.Find("volitional");
  const AgentSummary* fixed = s.Find("fixed");
  const AgentSummary* random = s.Find("random");
  const Comparison* vf = s.FindComparison("volitional", "fixed", c);
  const Comparison* vr = s.FindComparison("volitional", "random", c);

  Claim faster{
      "volitional-faster-than-fixed",
      "Volitional needs fewer post-event episodes than Fixed: 65.48 vs 110.32",
      "", Verdict::kNotTestable};
  Claim large{"large-effect",
              "The difference is large: t(98) = 15.98, p < 0.001, d = 3.18", "",
              Verdict::kNotTestable};
  Claim mi{"volitional-more-coherent",
           "Volitional's policy is more coherent: MI 0.85 vs 0.78", "",
           Verdict::kNotTestable};
  if (vol && fixed && vf && (vol->by(c).n == 0 || fixed->by(c).n == 0)) {
    faster.measured = large.measured = mi.measured =
        "no trial of " +
        std::string(vol->by(c).n == 0 ? "volitional" : "fixed") +
        " mastered the map before the event: nothing re-converges";
  } else if (vol && fixed && vf) {
    const auto& v = vol->by(c);
    const auto& f = fixed->by(c);
    std::ostringstream m;
    m << "means " << Format(v.mean) << " vs " << Format(f.mean) << ", medians "
      << Format(v.median, 1) << " vs " << Format(f.median, 1)
      << ", Welch p = " << core::FormatPValue(vf->welch.p)
      << ", Mann-Whitney p = " << core::FormatPValue(vf->mann_whitney.p)
      << ", P(volitional faster) = " << Format(vf->mann_whitney.prob_a_less)
      << ", log-rank p = " << core::FormatPValue(vf->logrank.p) << label;
    faster.measured = m.str();
    faster.verdict =
        NeedsFewer(*vf) ? Verdict::kSupported : Verdict::kNotSupported;
    std::ostringstream e;
    e << "t(" << Format(vf->student.df, 0) << ") = " << Format(vf->student.t)
      << ", p = " << core::FormatPValue(vf->student.p)
      << ", d = " << Format(vf->cohens_d)
      << " (volitional minus fixed: negative when volitional needs fewer; "
         "the paper's 15.98 and 3.18 read -15.98 and -3.18 so)";
    large.measured = e.str();
    large.verdict =
        vf->cohens_d <= -0.8 && vf->student.p < kAlpha && NeedsFewer(*vf)
            ? Verdict::kSupported
            : Verdict::kNotSupported;
    std::ostringstream i;
    i << "MI " << Format(vol->mi_bits.mean, 3) << " vs "
      << Format(fixed->mi_bits.mean, 3)
      << " bits, Welch p = " << core::FormatPValue(vf->mi_welch.p);
    mi.measured = i.str();
    mi.verdict =
        vol->mi_bits.mean > fixed->mi_bits.mean && vf->mi_welch.p < kAlpha
            ? Verdict::kSupported
            : Verdict::kNotSupported;
  } else {
    faster.measured = large.measured = mi.measured =
        "needs the fixed and volitional agents";
  }
  claims.push_back(faster);
  claims.push_back(large);

  Claim slow{"random-fails",
             "Random fails to converge consistently: mean 482.14 (SD 42.89)",
             "", Verdict::kNotTestable};
  if (vol && fixed && random && vr &&
      (vol->by(c).n == 0 || fixed->by(c).n == 0 || random->by(c).n == 0)) {
    slow.measured = "an agent had no trial that mastered the map";
  } else if (vol && fixed && random && vr) {
    const Comparison fr = CompareAgents(result, "fixed", "random", c);
    const auto& r = random->by(c);
    std::ostringstream m;
    m << "Random mean " << Format(r.mean) << " with " << r.censored << "/"
      << r.n << " censored; vs Volitional Mann-Whitney p = "
      << core::FormatPValue(vr->mann_whitney.p)
      << " and log-rank p = " << core::FormatPValue(vr->logrank.p)
      << ", vs Fixed " << core::FormatPValue(fr.mann_whitney.p) << " and "
      << core::FormatPValue(fr.logrank.p) << label;
    slow.measured = m.str();
    // Volitional and fixed both need fewer episodes than random.
    const bool slowest = NeedsFewer(*vr) && NeedsFewer(fr);
    slow.verdict = slowest ? Verdict::kSupported : Verdict::kNotSupported;
  } else {
    slow.measured = "needs the fixed, random and volitional agents";
  }
  claims.push_back(slow);
  claims.push_back(mi);

  Claim sampen{"faster-chaos-to-order",
               "Sample entropy shows a faster chaos-to-order transition", "",
               Verdict::kNotTestable};
  std::ostringstream m;
  m << "reported only in words; SampEn at convergence:";
  for (const auto& a : s.agents)
    m << " " << a.name << " " << Format(a.sampen.mean, 3);
  m << " (traces in episodes.csv)";
  sampen.measured = m.str();
  claims.push_back(sampen);
  return claims;
}

}  // namespace

nlohmann::json EpisodesSummaryToJson(const EpisodesSummary& s) {
  return {{"n", s.n},
          {"converged", s.converged},
          {"censored", s.censored},
          {"mean", core::JsonNumber(s.mean)},
          {"sd", core::JsonNumber(s.sd)},
          {"median", core::JsonNumber(s.median)},
          {"iqm", core::JsonNumber(s.iqm)},
          {"ci95", core::JsonInterval(s.iqm_ci95)},
          {"km_median", core::JsonNumber(s.km_median)}};
}

namespace {

nlohmann::json MeanSdJson(const MeanSd& m) {
  return {{"n", m.n},
          {"mean", core::JsonNumber(m.mean)},
          {"sd", core::JsonNumber(m.sd)}};
}

}  // namespace

nlohmann::json ComparisonToJson(const Comparison& c) {
  return {
      {"a", c.a},
      {"b", c.b},
      {"criterion", CriterionName(c.criterion)},
      {"student_t", core::JsonNumber(c.student.t)},
      {"student_df", core::JsonNumber(c.student.df)},
      {"student_p", core::JsonNumber(c.student.p)},
      {"welch_t", core::JsonNumber(c.welch.t)},
      {"welch_df", core::JsonNumber(c.welch.df)},
      {"welch_p", core::JsonNumber(c.welch.p)},
      {"cohens_d", core::JsonNumber(c.cohens_d)},
      {"mann_whitney_u", core::JsonNumber(c.mann_whitney.u)},
      {"mann_whitney_p", core::JsonNumber(c.mann_whitney.p)},
      {"prob_a_fewer_episodes", core::JsonNumber(c.mann_whitney.prob_a_less)},
      {"logrank_chi2", core::JsonNumber(c.logrank.chi_squared)},
      {"logrank_p", core::JsonNumber(c.logrank.p)},
      {"mi_welch_p", core::JsonNumber(c.mi_welch.p)}};
}

const char* VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kSupported:
      return "supported";
    case Verdict::kNotSupported:
      return "not supported";
    case Verdict::kNotTestable:
      return "not testable";
  }
  return "?";
}

const std::vector<PaperFigures::Row>& PaperFigures::Rows() {
  static const std::vector<Row> rows = {
      {"fixed", 110.32, 15.67, 0.78},
      {"random", 482.14, 42.89, std::numeric_limits<double>::quiet_NaN()},
      {"volitional", 65.48, 12.34, 0.85},
  };
  return rows;
}

const AgentSummary* ReplicateSummary::Find(const std::string& name) const {
  for (const auto& a : agents) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const Comparison* ReplicateSummary::FindComparison(const std::string& a,
                                                   const std::string& b,
                                                   Criterion criterion) const {
  for (const auto& c : comparisons) {
    if (c.a == a && c.b == b && c.criterion == criterion) return &c;
  }
  return nullptr;
}

ReplicateSummary Summarize(const ReplicateResult& result) {
  ReplicateSummary s;
  const auto& options = result.options;
  // The bootstrap intervals dominate: compute the (agent, criterion) summaries
  // in parallel, each with its own seed.
  const int num_agents = static_cast<int>(options.agents.size());
  std::vector<EpisodesSummary> episodes(2 * num_agents);
  core::ParallelFor(2 * num_agents, options.threads, [&](int i) {
    const std::string& name = options.agents[i / 2];
    const Criterion c = i % 2 == 0 ? Criterion::kGreedy : Criterion::kBehaviour;
    episodes[i] =
        SummarizeEpisodes(Mastered(result.TrialsOf(name)), c, options, name);
  });
  for (int i = 0; i < num_agents; ++i) {
    const std::string& name = options.agents[i];
    const auto trials = result.TrialsOf(name);
    AgentSummary a;
    a.name = name;
    a.n = static_cast<int>(trials.size());
    std::vector<double> mi, sampen;
    double triggers = 0;
    for (const auto* t : trials) {
      a.mastered += t->mastered ? 1 : 0;
      if (!t->mastered) continue;
      mi.push_back(t->mi_bits);
      sampen.push_back(t->sampen);
      triggers += t->triggers_after_event;
    }
    a.greedy = episodes[2 * i];
    a.behaviour = episodes[2 * i + 1];
    a.mi_bits = SummarizeFinite(mi);
    a.sampen = SummarizeFinite(sampen);
    a.triggers_after_event = a.mastered == 0 ? 0 : triggers / a.mastered;
    s.agents.push_back(a);
  }
  const bool has_volitional = s.Find("volitional") != nullptr;
  for (const Criterion c :
       {options.criterion, options.criterion == Criterion::kGreedy
                               ? Criterion::kBehaviour
                               : Criterion::kGreedy}) {
    for (const auto& name : options.agents) {
      if (!has_volitional || name == "volitional") continue;
      s.comparisons.push_back(CompareAgents(result, "volitional", name, c));
    }
  }
  s.claims = JudgeClaims(result, s);
  return s;
}

nlohmann::json ConfigToJson(const ReplicateOptions& o) {
  return core::ToJson(o.ResolvedConfig());
}

nlohmann::json SummaryToJson(const ReplicateResult& result,
                             const ReplicateSummary& summary) {
  const Criterion headline = result.options.criterion;
  nlohmann::json paper = {
      {"source", "Ohm 2025, Research Square, doi 10.21203/rs.3.rs-7503326/v1"},
      {"student_t", PaperFigures::kStudentT},
      {"student_df", PaperFigures::kStudentDf},
      {"cohens_d", PaperFigures::kCohensD},
      {"sign",
       "fixed minus volitional, as the paper reports them; the "
       "comparisons' t and d are volitional minus the other agent"}};
  for (const auto& row : PaperFigures::Rows()) {
    paper["agents"][row.agent] = {{"mean", row.mean},
                                  {"sd", row.sd},
                                  {"mi_bits", core::JsonNumber(row.mi)}};
  }
  nlohmann::json agents = nlohmann::json::object();
  nlohmann::json criteria = {{"greedy", nlohmann::json::object()},
                             {"behaviour", nlohmann::json::object()}};
  for (const auto& a : summary.agents) {
    const EpisodesSummary& h = a.by(headline);
    agents[a.name] = {{"n", a.n},
                      {"mastered", a.mastered},
                      {"converged", h.converged},
                      {"censored", h.censored},
                      {"episodes_to_convergence", EpisodesSummaryToJson(h)},
                      {"mi_bits", MeanSdJson(a.mi_bits)},
                      {"sampen", MeanSdJson(a.sampen)},
                      {"triggers_after_event", a.triggers_after_event}};
    criteria["greedy"][a.name] = EpisodesSummaryToJson(a.greedy);
    criteria["behaviour"][a.name] = EpisodesSummaryToJson(a.behaviour);
  }
  nlohmann::json comparisons = nlohmann::json::array();
  nlohmann::json all_comparisons = nlohmann::json::array();
  for (const auto& c : summary.comparisons) {
    if (c.criterion == headline) comparisons.push_back(ComparisonToJson(c));
    all_comparisons.push_back(ComparisonToJson(c));
  }
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& c : summary.claims) {
    claims.push_back({{"id", c.id},
                      {"paper", c.statement},
                      {"measured", c.measured},
                      {"verdict", VerdictName(c.verdict)}});
  }
  return {{"command", "replicate"},
          {"schema", core::kOutputSchema},
          {"version", core::Version()},
          {"config", ConfigToJson(result.options)},
          {"headline_criterion", CriterionName(headline)},
          {"paper", paper},
          {"agents", agents},
          {"comparisons", comparisons},
          {"criteria", criteria},
          {"all_comparisons", all_comparisons},
          {"claims", claims},
          {"timing",
           {{"wall_seconds", result.wall_seconds},
            {"environment_steps", result.TotalSteps()},
            {"threads", result.options.threads}}}};
}

}  // namespace volohm::replicate
