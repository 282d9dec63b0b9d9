// A smooth model of recovery cost against one meta-parameter x > 0 (the decay
// rate), fitted by weighted least squares with bounds (Ceres, private), and its
// minimiser with a delta-method confidence interval.
//
// Models:
//   inverse-linear  R(x) = a / x + b * x + c,        a, b >= 0
//                   minimiser sqrt(a / b)
//   log-quadratic   R(x) = c + g * u + h / 2 * u^2,  u = ln x - mean ln x,
//                   h >= 0, minimiser exp(mean ln x - g / h)
//
// The runs at each x are one group: the fit is to the group means, weighted by
// n / variance (a group's variance is floored at a quarter of the pooled
// within-group variance, so a group that happens to agree with itself does
// not take all the weight). Censored runs enter at their budget and are
// counted per group. The covariance is scaled by max(1, chi^2 / dof), so a
// misfitting model widens its own intervals; intervals use Student's t with
// groups - 3 degrees of freedom. The minimiser's interval is built in log
// space (the delta method on ln x*), so it stays positive.
#pragma once

#include <string>
#include <vector>

#include "core/statistics.h"

namespace volohm::tune {

enum class SurfaceModel { kInverseLinear, kLogQuadratic };
const char* SurfaceModelName(SurfaceModel model);
SurfaceModel ParseSurfaceModel(const std::string& text);  // throws InputError

struct SurfacePoint {
  double x = 0;     // the meta-parameter, > 0
  double cost = 0;  // the budget when censored
  bool censored = false;
};

struct SurfaceOptions {
  SurfaceModel model = SurfaceModel::kInverseLinear;
  double confidence = 0.95;
  void Validate() const;
};

struct SurfaceGroup {
  double x = 0;
  int n = 0;
  int censored = 0;
  double mean = 0;
  double sd = 0;      // sample SD of the runs (0 for one run)
  double weight = 0;  // n / floored variance
  double fitted = 0;
  double residual = 0;  // mean - fitted
};

struct SurfaceFit {
  SurfaceModel model = SurfaceModel::kInverseLinear;
  std::vector<std::string> names;  // {a, b, c} or {c, g, h}
  std::vector<double> params;
  std::vector<double> std_errors;
  double center = 0;  // log-quadratic: the mean ln x the model is centred on
  // The model's minimiser over the swept range [x_min, x_max].
  double optimum = 0;
  double optimum_cost = 0;  // the model at `optimum`
  // The unconstrained minimiser lies strictly inside the swept range and the
  // interval is defined. When false, `optimum` is the range's edge, the
  // interval is NaN and `note` says why.
  bool interior = false;
  core::Interval optimum_ci;
  std::string note;
  double r2 = 0;        // weighted, on the group means
  double chi2_dof = 0;  // weighted residual sum of squares / (groups - 3)
  int runs = 0;
  int censored = 0;
  std::vector<SurfaceGroup> groups;  // ascending x
  double Predict(double x) const;
};

// The runs grouped by x, ascending: n, censored, mean and SD of each group
// (weight, fitted and residual are left 0: they belong to a fit).
std::vector<SurfaceGroup> GroupSurfacePoints(
    const std::vector<SurfacePoint>& points);

// Throws InputError naming `source` when a point is not finite or x <= 0,
// when fewer than 4 distinct x values are given, or when every run is
// censored.
SurfaceFit FitResponseSurface(const std::vector<SurfacePoint>& points,
                              const SurfaceOptions& options,
                              const std::string& source);

}  // namespace volohm::tune
