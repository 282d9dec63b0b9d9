// The fits of `volohm tune` over its data: a decay fit per post-event trace
// (the policy entropy from its peak, the return from the event), each agent's
// entropy-matched rate (the median fitted kappa: how fast the learner itself
// settles), the response surface of recovery cost against the decay rate, and
// the best rate of the swept grid itself.
#pragma once

#include <string>
#include <vector>

#include "experiments/tune/decay_fit.h"
#include "experiments/tune/response_surface.h"
#include "experiments/tune/tune_data.h"

namespace volohm::tune {

struct TraceFit {
  std::string source;
  std::string agent;
  std::string curve;  // "entropy" or "return"
  int start = 0;      // post-event episode index the fit starts at (t = 0)
  bool fitted = false;
  std::string skipped;  // why not, when not fitted (too few points, ...)
  DecayFit fit;
  std::vector<double> y;  // the fitted points, from `start`
  // The returns were all 0 or 1 (success or not): a decay curve through
  // them means nothing, so `y` is the success rate over the last
  // kSuccessWindow episodes and nothing is fitted.
  bool binary = false;
};

inline constexpr int kSuccessWindow = 5;

struct EntropyRate {
  std::string agent;
  int traces = 0;
  int identifiable = 0;
  double median_kappa = 0;  // NaN when no trace was identifiable
  core::Interval kappa_quartiles;
};

struct GridBest {
  double rate = 0;  // the swept rate with the lowest mean cost
  double mean_cost = 0;
  int evaluations = 0;  // runs behind the grid
};

struct TuneAnalysisOptions {
  DecayFitOptions decay;
  SurfaceOptions surface;
  int threads = 1;  // for the trace fits; results do not depend on it
};

struct TuneAnalysis {
  std::vector<TraceFit> fits;  // in trace order, entropy then return
  std::vector<EntropyRate> entropy_rates;
  SurfaceFit surface;
  GridBest grid;
  double fit_seconds = 0;  // wall time of the trace fits
};

// Throws InputError when the runs cannot carry a surface (too few rates,
// every run censored: see FitResponseSurface).
TuneAnalysis AnalyzeTune(const TuneData& data,
                         const TuneAnalysisOptions& options);

// The median entropy kappa of the fixed-epsilon reference traces (the
// learner's own settling rate, per episode); NaN when there are none.
double EntropyMatchedRate(const TuneAnalysis& analysis);

// The runs of `data` as surface points (rate, cost, censored).
std::vector<SurfacePoint> SurfacePointsOf(const TuneData& data);

// The group with the lowest mean cost, and the runs behind all groups.
GridBest BestOfGroups(const std::vector<SurfaceGroup>& groups);

}  // namespace volohm::tune
