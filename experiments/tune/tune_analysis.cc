#include "experiments/tune/tune_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "core/check.h"
#include "core/parallel.h"

namespace volohm::tune {
namespace {

// Fits `y` from index `start` on, with t counted from there.
TraceFit FitCurve(const TuneTrace& trace, const std::string& curve,
                  const std::vector<double>& y, int start,
                  const DecayFitOptions& options) {
  TraceFit f;
  f.source = trace.source;
  f.agent = trace.agent;
  f.curve = curve;
  f.start = start;
  f.y.assign(y.begin() + start, y.end());
  std::vector<double> t(f.y.size());
  for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i);
  try {
    f.fit = FitDecay(t, f.y, options, trace.source + " (" + curve + ")");
    f.fitted = true;
  } catch (const core::InputError& e) {
    f.skipped = e.what();
  }
  return f;
}

bool IsBinary(const std::vector<double>& y) {
  return !y.empty() && std::all_of(y.begin(), y.end(),
                                   [](double v) { return v == 0 || v == 1; });
}

// A trace of 0/1 returns: its success rate over the last kSuccessWindow
// episodes, shown, not fitted.
TraceFit SuccessRate(const TuneTrace& trace) {
  TraceFit f;
  f.source = trace.source;
  f.agent = trace.agent;
  f.curve = "return";
  f.binary = true;
  f.skipped = "returns are 0 or 1: the success rate is shown, not fitted";
  double sum = 0;
  for (size_t i = 0; i < trace.returns.size(); ++i) {
    sum += trace.returns[i];
    if (i >= kSuccessWindow) sum -= trace.returns[i - kSuccessWindow];
    f.y.push_back(sum / std::min<size_t>(i + 1, kSuccessWindow));
  }
  return f;
}

// The entropy decays from its peak: a triggered spike comes some episodes
// after the event. The peak is sought in the first half of the trace.
int PeakIndex(const std::vector<double>& y) {
  const auto half = y.begin() + (y.size() + 1) / 2;
  return static_cast<int>(std::max_element(y.begin(), half) - y.begin());
}

}  // namespace

double EntropyMatchedRate(const TuneAnalysis& analysis) {
  for (const EntropyRate& r : analysis.entropy_rates) {
    if (r.agent == "fixed") return r.median_kappa;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<SurfacePoint> SurfacePointsOf(const TuneData& data) {
  std::vector<SurfacePoint> points;
  for (const TuneRun& r : data.runs) {
    points.push_back({r.rate, r.cost, r.censored});
  }
  return points;
}

GridBest BestOfGroups(const std::vector<SurfaceGroup>& groups) {
  GridBest best;
  best.mean_cost = std::numeric_limits<double>::infinity();
  for (const auto& g : groups) {
    best.evaluations += g.n;
    if (g.mean < best.mean_cost) {
      best.mean_cost = g.mean;
      best.rate = g.x;
    }
  }
  return best;
}

TuneAnalysis AnalyzeTune(const TuneData& data,
                         const TuneAnalysisOptions& options) {
  TuneAnalysis a;
  const std::vector<SurfacePoint> points = SurfacePointsOf(data);
  VOLOHM_THROW_UNLESS(!points.empty(), "no runs of agent '"
                                           << data.agent
                                           << "' in the logs, so no surface "
                                              "can be fitted");
  a.surface = FitResponseSurface(points, options.surface,
                                 "the " + data.agent + " runs");
  a.grid = BestOfGroups(a.surface.groups);

  // Two fits per trace; each slot is written by one task.
  const auto start = std::chrono::steady_clock::now();
  std::vector<TraceFit> entropy(data.traces.size()),
      returns(data.traces.size());
  std::vector<char> has_entropy(data.traces.size(), 0);
  core::ParallelFor(
      static_cast<int>(data.traces.size()), options.threads, [&](int i) {
        const TuneTrace& trace = data.traces[i];
        if (!trace.entropy.empty()) {
          has_entropy[i] = 1;
          entropy[i] = FitCurve(trace, "entropy", trace.entropy,
                                PeakIndex(trace.entropy), options.decay);
        }
        returns[i] =
            IsBinary(trace.returns)
                ? SuccessRate(trace)
                : FitCurve(trace, "return", trace.returns, 0, options.decay);
      });
  a.fit_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  for (size_t i = 0; i < data.traces.size(); ++i) {
    if (has_entropy[i]) a.fits.push_back(std::move(entropy[i]));
  }
  for (auto& f : returns) a.fits.push_back(std::move(f));

  std::map<std::string, std::vector<double>> kappas;
  std::map<std::string, int> counts;
  std::vector<std::string> order;
  for (const TraceFit& f : a.fits) {
    if (f.curve != "entropy") continue;
    if (!counts.count(f.agent)) order.push_back(f.agent);
    ++counts[f.agent];
    if (f.fitted && f.fit.identifiable) {
      kappas[f.agent].push_back(f.fit.kappa.value);
    }
  }
  for (const std::string& agent : order) {
    EntropyRate r;
    r.agent = agent;
    r.traces = counts[agent];
    std::vector<double> k = kappas[agent];
    r.identifiable = static_cast<int>(k.size());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.median_kappa = nan;
    r.kappa_quartiles = {nan, nan};
    if (!k.empty()) {
      std::sort(k.begin(), k.end());
      r.median_kappa = core::Median(k);
      r.kappa_quartiles = {k[k.size() / 4], k[(3 * k.size()) / 4]};
    }
    a.entropy_rates.push_back(r);
  }
  return a;
}

}  // namespace volohm::tune
