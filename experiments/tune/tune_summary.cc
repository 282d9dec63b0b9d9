#include "experiments/tune/tune_summary.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/csv_table.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"

namespace volohm::tune {
namespace {

using core::Fixed;
using core::JsonNumber;

nlohmann::json ParameterJson(const FittedParameter& p) {
  return {{"value", JsonNumber(p.value)},
          {"stderr", JsonNumber(p.std_error)},
          {"ci", core::JsonInterval(p.ci)}};
}

nlohmann::json FitJson(const TraceFit& f) {
  nlohmann::json j = {{"source", f.source},
                      {"agent", f.agent},
                      {"curve", f.curve},
                      {"start", f.start},
                      {"fitted", f.fitted}};
  if (!f.fitted) {
    j["skipped"] = f.skipped;
    return j;
  }
  j["n"] = f.fit.n;
  j["y0"] = ParameterJson(f.fit.y0);
  j["y_inf"] = ParameterJson(f.fit.y_inf);
  j["kappa"] = ParameterJson(f.fit.kappa);
  j["sigma"] = JsonNumber(f.fit.sigma);
  j["r2"] = JsonNumber(f.fit.r2);
  j["outliers"] = f.fit.outliers;
  j["identifiable"] = f.fit.identifiable;
  if (!f.fit.note.empty()) j["note"] = f.fit.note;
  return j;
}

nlohmann::json GroupsJson(const std::vector<SurfaceGroup>& groups) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& g : groups) {
    out.push_back({{"rate", g.x},
                   {"n", g.n},
                   {"censored", g.censored},
                   {"mean", JsonNumber(g.mean)},
                   {"sd", JsonNumber(g.sd)},
                   {"weight", JsonNumber(g.weight)},
                   {"fitted", JsonNumber(g.fitted)},
                   {"residual", JsonNumber(g.residual)}});
  }
  return out;
}

nlohmann::json SurfaceJson(const SurfaceFit& s,
                           learning::VolitionalDecay decay) {
  nlohmann::json params, stderrs;
  for (size_t i = 0; i < s.names.size(); ++i) {
    params[s.names[i]] = JsonNumber(s.params[i]);
    stderrs[s.names[i]] = JsonNumber(s.std_errors[i]);
  }
  nlohmann::json j = {{"model", SurfaceModelName(s.model)},
                      {"parameter", DecayRateName(decay)},
                      {"params", params},
                      {"stderr", stderrs},
                      {"optimum", JsonNumber(s.optimum)},
                      {"optimum_cost", JsonNumber(s.optimum_cost)},
                      {"optimum_ci95", core::JsonInterval(s.optimum_ci)},
                      {"interior", s.interior},
                      {"r2", JsonNumber(s.r2)},
                      {"chi2_dof", JsonNumber(s.chi2_dof)},
                      {"runs", s.runs},
                      {"censored", s.censored},
                      {"groups", GroupsJson(s.groups)}};
  if (s.model == SurfaceModel::kLogQuadratic) j["center_ln_rate"] = s.center;
  if (!s.note.empty()) j["note"] = s.note;
  return j;
}

// `v` to 3 significant digits.
std::string Sig(double v) {
  if (!std::isfinite(v)) return Fixed(v, 0);
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

// "grid-best" -> "grid_best".
std::string JsonKey(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

// factor = exp(-lambda) for the multiplicative decay, else the rate.
std::string RateWithFactor(double lambda, learning::VolitionalDecay decay) {
  std::ostringstream s;
  s << Fixed(lambda, 4);
  if (decay == learning::VolitionalDecay::kMultiplicative) {
    s << " (factor " << Fixed(std::exp(-lambda), 4) << ")";
  }
  return s.str();
}

}  // namespace

GridSearch SummarizeGridSearch(const TuneData& fine, const SurfaceFit& fitted) {
  GridSearch g;
  g.ran = true;
  g.groups = GroupSurfacePoints(SurfacePointsOf(fine));
  g.best = BestOfGroups(g.groups);
  g.fit_evaluations = fitted.runs;
  double nearest = INFINITY;
  for (const SurfaceGroup& group : g.groups) {
    const double d = std::fabs(std::log(group.x / fitted.optimum));
    if (d < nearest) {
      nearest = d;
      g.rate_near_fitted = group.x;
      g.cost_near_fitted = group.mean;
    }
  }
  return g;
}

void JudgeRecommendation(TuneOutcome& o) {
  const SurfaceFit& f = o.analysis.surface;
  const double low = f.groups.empty() ? NAN : f.groups.front().x;
  const double high = f.groups.empty() ? NAN : f.groups.back().x;
  std::ostringstream why;
  if (!f.interior) {
    why << "the fitted surface has no optimum inside the swept range ("
        << f.note << ")";
  } else if (!(f.optimum_ci.low >= low && f.optimum_ci.high <= high)) {
    why << "the optimum is not placed: its 95% interval ["
        << Sig(f.optimum_ci.low) << ", " << Sig(f.optimum_ci.high)
        << "] reaches beyond the swept range [" << Sig(low) << ", " << Sig(high)
        << "]";
  } else if (o.validation && o.validation->verdict != "better") {
    why << "the held-out check finds the tuned rate " << o.validation->verdict
        << (o.validation->verdict == "equal" ? " to" : " than")
        << " the default";
  }
  o.caveat = why.str();
  o.recommended = o.caveat.empty();
}

nlohmann::json TunedConfigJson(const TuneOutcome& o) {
  nlohmann::json volitional = {
      {"decay", core::NameOf(o.data.decay, learning::VolitionalDecayNames())}};
  if (o.data.decay == learning::VolitionalDecay::kMultiplicative) {
    volitional["factor"] = std::exp(-o.tuned_rate);
  } else {
    volitional["rate"] = o.tuned_rate;
  }
  return {{"volitional", volitional}};
}

nlohmann::json TuneSummaryToJson(const TuneOutcome& o) {
  nlohmann::json fits = nlohmann::json::array();
  for (const TraceFit& f : o.analysis.fits) fits.push_back(FitJson(f));
  nlohmann::json rates = nlohmann::json::array();
  for (const EntropyRate& r : o.analysis.entropy_rates) {
    rates.push_back(
        {{"agent", r.agent},
         {"traces", r.traces},
         {"identifiable", r.identifiable},
         {"median_kappa", JsonNumber(r.median_kappa)},
         {"kappa_quartiles", core::JsonInterval(r.kappa_quartiles)}});
  }
  const GridSearch& g = o.grid_search;
  nlohmann::json grid = {{"ran", g.ran},
                         {"optimum", JsonNumber(g.best.rate)},
                         {"optimum_mean_cost", JsonNumber(g.best.mean_cost)},
                         {"evaluations", g.best.evaluations},
                         {"fit_evaluations", g.fit_evaluations},
                         {"rate_near_fitted", JsonNumber(g.rate_near_fitted)},
                         {"cost_near_fitted", JsonNumber(g.cost_near_fitted)}};
  if (g.ran) grid["groups"] = GroupsJson(g.groups);
  nlohmann::json j = {
      {"command", "tune"},
      {"schema", core::kOutputSchema},
      {"version", core::Version()},
      {"invocation", o.invocation},
      {"data",
       {{"kind", o.data.kind},
        {"target", o.target},
        {"agent", o.data.agent},
        {"sources", o.data.sources},
        {"traces", o.data.traces.size()},
        {"runs", o.data.runs.size()},
        {"base_config", o.data.config}}},
      {"fits", fits},
      {"fit_seconds", o.analysis.fit_seconds},
      {"entropy_rates", rates},
      {"surface", SurfaceJson(o.analysis.surface, o.data.decay)},
      {"grid_search", grid},
      {"default_rate", o.default_rate},
      {"tuned_rate", o.tuned_rate},
      {"tuned", TunedConfigJson(o)},
      {"recommended", o.recommended},
      {"caveat", o.caveat},
      {"wall_seconds", o.wall_seconds}};
  if (o.validation) {
    const Validation& v = *o.validation;
    nlohmann::json val = {
        {"seed", v.seed}, {"trials", v.trials}, {"verdict", v.verdict}};
    for (const ValidationArm& arm : v.arms) {
      nlohmann::json a = replicate::EpisodesSummaryToJson(arm.summary);
      a["rate"] = arm.rate;
      val[JsonKey(arm.name)] = a;
    }
    for (const replicate::Comparison& c : v.comparisons) {
      val[c.b == "default" ? "comparison" : "comparison_" + JsonKey(c.b)] =
          replicate::ComparisonToJson(c);
    }
    j["validation"] = val;
  }
  return j;
}

std::string FormatTuneReport(const TuneOutcome& o) {
  std::ostringstream out;
  const SurfaceFit& s = o.analysis.surface;
  out << "volohm tune: " << o.data.agent << " on " << o.target << ", "
      << o.data.runs.size() << " runs at " << s.groups.size()
      << " decay rates (" << DecayRateName(o.data.decay)
      << "); cost = post-event episodes to recovery\n\n";

  out << "Policy-entropy decay fits (from each trace's peak; kappa per "
         "episode):\n";
  core::TextTable rates(
      {"agent", "traces", "identifiable", "median kappa", "quartiles"});
  for (const EntropyRate& r : o.analysis.entropy_rates) {
    rates.AddRow({r.agent, std::to_string(r.traces),
                  std::to_string(r.identifiable), Fixed(r.median_kappa, 4),
                  "[" + Fixed(r.kappa_quartiles.low, 4) + ", " +
                      Fixed(r.kappa_quartiles.high, 4) + "]"});
  }
  if (o.analysis.entropy_rates.empty()) {
    out << "  (no policy-entropy traces in the logs)\n";
  } else {
    out << rates.Render();
  }
  int fitted = 0, identifiable = 0, total = 0, binary = 0;
  for (const TraceFit& f : o.analysis.fits) {
    if (f.curve != "return") continue;
    ++total;
    binary += f.binary;
    fitted += f.fitted;
    identifiable += f.fitted && f.fit.identifiable;
  }
  out << "Return recovery fits: " << identifiable << " of " << total
      << " traces identifiable (" << total - fitted - binary
      << " too short to fit";
  if (binary > 0) {
    out << "; " << binary
        << " not fitted: their returns are 0 or 1, success or not, and a "
           "decay curve through them would mean nothing (return_fits.png "
           "shows the success rate over the last "
        << kSuccessWindow << " episodes)";
  }
  out << "); " << Fixed(o.analysis.fit_seconds * 1e3, 1)
      << " ms for all fits\n\n";

  out << "Response surface (" << SurfaceModelName(s.model) << "), weighted "
      << "least squares on the means of " << s.runs << " runs (" << s.censored
      << " censored at the budget):\n";
  for (size_t i = 0; i < s.names.size(); ++i) {
    out << "  " << s.names[i] << " = " << Sig(s.params[i]) << " +- "
        << Sig(s.std_errors[i]) << "\n";
  }
  out << "  R^2 = " << Fixed(s.r2, 3)
      << ", chi^2/dof = " << Fixed(s.chi2_dof, 2) << "\n";
  core::TextTable groups(
      {"rate", "runs", "censored", "mean cost", "sd", "fitted", "residual"});
  for (const auto& g : s.groups) {
    groups.AddRow({Fixed(g.x, 4), std::to_string(g.n),
                   std::to_string(g.censored), Fixed(g.mean, 2), Fixed(g.sd, 2),
                   Fixed(g.fitted, 2), Fixed(g.residual, 2)});
  }
  out << groups.Render();
  out << "Optimum: rate " << RateWithFactor(s.optimum, o.data.decay)
      << ", fitted cost " << Fixed(s.optimum_cost, 2);
  if (s.interior) {
    out << ", 95% CI [" << Sig(s.optimum_ci.low) << ", "
        << Sig(s.optimum_ci.high) << "]\n";
    if (s.optimum_ci.low < s.groups.front().x ||
        s.optimum_ci.high > s.groups.back().x) {
      out << "  The interval runs beyond the swept range: the surface is "
             "too flat near its minimum for the data to place it.\n";
    }
  } else {
    out << "\n  " << s.note << "\n";
  }
  out << "Default: rate " << RateWithFactor(o.default_rate, o.data.decay)
      << "\n\n";

  const GridSearch& g = o.grid_search;
  if (g.ran) {
    out << "Exhaustive grid search: " << g.groups.size() << " rates, "
        << g.best.evaluations << " runs (the fit used " << g.fit_evaluations
        << ", "
        << Fixed(static_cast<double>(g.best.evaluations) /
                     std::max(1, g.fit_evaluations),
                 1)
        << "x fewer): best rate " << RateWithFactor(g.best.rate, o.data.decay)
        << ", mean cost " << Fixed(g.best.mean_cost, 2)
        << "; at the grid rate nearest the fitted optimum ("
        << Fixed(g.rate_near_fitted, 4) << ") " << Fixed(g.cost_near_fitted, 2)
        << "\n\n";
  } else {
    out << "Grid search over the logged rates: best "
        << RateWithFactor(g.best.rate, o.data.decay) << ", mean cost "
        << Fixed(g.best.mean_cost, 2) << " (" << g.best.evaluations
        << " runs)\n\n";
  }

  if (o.validation) {
    const Validation& v = *o.validation;
    out << "Held-out validation: " << v.trials << " trials per arm, seed "
        << v.seed << " (the sweep never saw it):\n";
    core::TextTable t(
        {"arm", "rate", "n", "censored", "mean", "median", "IQM [95% CI]"});
    for (const ValidationArm& arm : v.arms) {
      const replicate::EpisodesSummary& e = arm.summary;
      t.AddRow({arm.name, RateWithFactor(arm.rate, o.data.decay),
                std::to_string(e.n), std::to_string(e.censored),
                Fixed(e.mean, 2), Fixed(e.median, 1),
                Fixed(e.iqm, 1) + " [" + Fixed(e.iqm_ci95.low, 1) + ", " +
                    Fixed(e.iqm_ci95.high, 1) + "]"});
    }
    out << t.Render();
    for (const replicate::Comparison& cmp : v.comparisons) {
      out << "tuned vs " << cmp.b
          << ": Mann-Whitney p = " << core::FormatPValue(cmp.mann_whitney.p)
          << ", P(tuned needs fewer) = "
          << Fixed(cmp.mann_whitney.prob_a_less, 2)
          << ", Welch p = " << core::FormatPValue(cmp.welch.p)
          << ", log-rank p = " << core::FormatPValue(cmp.logrank.p) << "\n";
    }
    const char* relation = v.verdict == "better"  ? "better than"
                           : v.verdict == "worse" ? "worse than"
                                                  : "equal to";
    out << "Verdict: the tuned rate is " << relation
        << " the default on held-out seeds"
        << (v.verdict == "equal" ? " (no significant difference at 0.05)"
                                 : " (Mann-Whitney p < 0.05)")
        << "\n";
  }
  out << "\n"
      << (o.recommended
              ? "Recommended: the tuned rate (tuned.json)" +
                    std::string(o.validation ? ""
                                             : "; not checked on held-out "
                                               "seeds (--validate N)")
              : "Not recommended: " + o.caveat +
                    ". No tuned.json is written unless --write-anyway asks")
      << "\n";
  return out.str();
}

}  // namespace volohm::tune
