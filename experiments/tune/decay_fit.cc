#include "experiments/tune/decay_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>

#include "core/check.h"
#include "experiments/tune/internal/quiet_ceres.h"

namespace volohm::tune {
namespace {

constexpr int kNumParams = 3;  // y_inf, y_0, kappa
constexpr int kRateGrid = 60;  // log-spaced rates for the starting point

// (y - model(t)) / scale, for parameters {y_inf, y_0, kappa}.
struct DecayResidual {
  DecayResidual(double t, double y, double inv_scale)
      : t(t), y(y), inv_scale(inv_scale) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    residual[0] =
        (T(y) - (p[0] + (p[1] - p[0]) * exp(-p[2] * T(t)))) * T(inv_scale);
    return true;
  }
  double t, y, inv_scale;
};

struct LinearFit {
  double y_inf = 0;
  double y0 = 0;
  double rss = std::numeric_limits<double>::infinity();
};

// For a fixed rate the model is linear in (y_inf, y_0): least squares on the
// columns (1 - e^{-kt}, e^{-kt}).
LinearFit FitAtRate(const std::vector<double>& t, const std::vector<double>& y,
                    double kappa) {
  double saa = 0, sab = 0, sbb = 0, say = 0, sby = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double b = std::exp(-kappa * t[i]);
    const double a = 1 - b;
    saa += a * a;
    sab += a * b;
    sbb += b * b;
    say += a * y[i];
    sby += b * y[i];
  }
  LinearFit fit;
  const double det = saa * sbb - sab * sab;
  if (!(std::fabs(det) > 1e-12 * (saa * sbb + 1e-300))) return fit;
  fit.y_inf = (say * sbb - sby * sab) / det;
  fit.y0 = (sby * saa - say * sab) / det;
  fit.rss = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double e = std::exp(-kappa * t[i]);
    const double r = y[i] - (fit.y_inf + (fit.y0 - fit.y_inf) * e);
    fit.rss += r * r;
  }
  return fit;
}

// 1.4826 * the median absolute residual: the noise SD under Gaussian noise,
// unmoved by a minority of outliers.
double RobustScale(std::vector<double> residuals) {
  for (double& r : residuals) r = std::fabs(r);
  return 1.4826 * core::Median(residuals);
}

FittedParameter MakeParameter(double value, double variance,
                              double t_quantile) {
  FittedParameter p;
  p.value = value;
  p.std_error = variance >= 0 ? std::sqrt(variance)
                              : std::numeric_limits<double>::infinity();
  p.ci = {value - t_quantile * p.std_error, value + t_quantile * p.std_error};
  return p;
}

}  // namespace

void DecayFitOptions::Validate() const {
  VOLOHM_THROW_UNLESS(huber_k > 0,
                      "decay fit: huber_k must be > 0, got " << huber_k);
  VOLOHM_THROW_UNLESS(min_points > kNumParams,
                      "decay fit: min_points must be > "
                          << kNumParams << ", got " << min_points);
  VOLOHM_THROW_UNLESS(
      confidence > 0 && confidence < 1,
      "decay fit: confidence must lie in (0, 1), got " << confidence);
  VOLOHM_THROW_UNLESS(
      max_iterations > 0,
      "decay fit: max_iterations must be > 0, got " << max_iterations);
}

double DecayFit::Predict(double t) const {
  return y_inf.value + (y0.value - y_inf.value) * std::exp(-kappa.value * t);
}

DecayFit FitDecay(const std::vector<double>& t, const std::vector<double>& y,
                  const DecayFitOptions& options, const std::string& source) {
  options.Validate();
  tune::internal::QuietCeresLogging();
  VOLOHM_THROW_UNLESS(t.size() == y.size(), source << ": " << t.size()
                                                   << " times but " << y.size()
                                                   << " values");
  VOLOHM_THROW_UNLESS(static_cast<int>(t.size()) >= options.min_points,
                      source << ": a decay fit needs at least "
                             << options.min_points << " points, got "
                             << t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    VOLOHM_THROW_UNLESS(std::isfinite(t[i]) && std::isfinite(y[i]),
                        source << ": point " << i << " is not finite (t = "
                               << t[i] << ", y = " << y[i] << ")");
  }
  const std::set<double> times(t.begin(), t.end());
  VOLOHM_THROW_UNLESS(times.size() >= 4,
                      source << ": a decay fit needs at least 4 distinct "
                                "times, got "
                             << times.size());

  // The rates the data can resolve: from a tenth of a decay over the whole
  // span to one finished within the smallest spacing.
  double min_spacing = std::numeric_limits<double>::infinity();
  for (auto it = std::next(times.begin()); it != times.end(); ++it) {
    min_spacing = std::min(min_spacing, *it - *std::prev(it));
  }
  const double span = *times.rbegin() - *times.begin();
  const double kappa_min = 0.1 / span;
  const double kappa_max = 10 / min_spacing;

  // Start from the best rate of a log grid, each with its exact linear fit.
  double start_kappa = kappa_min;
  LinearFit start;
  for (int i = 0; i < kRateGrid; ++i) {
    const double kappa =
        kappa_min * std::pow(kappa_max / kappa_min, i / (kRateGrid - 1.0));
    const LinearFit fit = FitAtRate(t, y, kappa);
    if (fit.rss < start.rss) {
      start = fit;
      start_kappa = kappa;
    }
  }
  VOLOHM_DEMAND(std::isfinite(start.rss));
  std::vector<double> start_residuals(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    start_residuals[i] =
        y[i] - (start.y_inf +
                (start.y0 - start.y_inf) * std::exp(-start_kappa * t[i]));
  }
  double scale = RobustScale(start_residuals);
  if (!(scale > 0)) scale = std::sqrt(start.rss / t.size());
  if (!(scale > 0)) scale = 1e-12 * (1 + std::fabs(start.y0));

  // Two rounds: the first scale comes from the least-squares start, which
  // outliers inflate; the second from the robust fit's own residuals.
  double p[kNumParams] = {start.y_inf, start.y0, start_kappa};
  ceres::Solver::Summary summary;
  std::unique_ptr<ceres::Problem> problem;
  for (int round = 0; round < 2; ++round) {
    if (round == 1) {
      std::vector<double> residuals(t.size());
      for (size_t i = 0; i < t.size(); ++i) {
        residuals[i] = y[i] - (p[0] + (p[1] - p[0]) * std::exp(-p[2] * t[i]));
      }
      const double refined = RobustScale(residuals);
      if (refined > 0) scale = refined;
    }
    problem = std::make_unique<ceres::Problem>();
    for (size_t i = 0; i < t.size(); ++i) {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<DecayResidual, 1, kNumParams>(
              new DecayResidual(t[i], y[i], 1 / scale)),
          new ceres::HuberLoss(options.huber_k), p);
    }
    problem->SetParameterLowerBound(p, 2, kappa_min);
    problem->SetParameterUpperBound(p, 2, kappa_max);
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options.max_iterations;
    solver.logging_type = ceres::SILENT;
    ceres::Solve(solver, problem.get(), &summary);
  }

  DecayFit fit;
  fit.n = static_cast<int>(t.size());
  // Huber's M-estimator covariance: (J'J)^-1 of the scaled residuals times
  // K^2 * sum(psi^2) / (n - p) / mean(psi')^2, with K = 1 + p / n *
  // var(psi') / mean(psi')^2 (Huber 1981, section 7.6).
  double rss = 0, psi_ss = 0, mean_y = 0, tss = 0;
  int inside = 0;
  for (const double v : y) mean_y += v / y.size();
  for (size_t i = 0; i < t.size(); ++i) {
    const double r = y[i] - (p[0] + (p[1] - p[0]) * std::exp(-p[2] * t[i]));
    const double z = r / scale;
    const double psi = std::clamp(z, -options.huber_k, options.huber_k);
    if (std::fabs(z) <= options.huber_k) {
      ++inside;
    } else {
      ++fit.outliers;
    }
    rss += r * r;
    psi_ss += psi * psi;
    tss += (y[i] - mean_y) * (y[i] - mean_y);
  }
  const double n = fit.n;
  const double mean_dpsi = std::max(inside, 1) / n;
  const double k_factor = 1 + kNumParams / n * (1 - mean_dpsi) / mean_dpsi;
  const double variance_scale =
      k_factor * k_factor * psi_ss / (n - kNumParams) / (mean_dpsi * mean_dpsi);
  fit.sigma = scale * std::sqrt(psi_ss / (n - kNumParams)) / mean_dpsi;
  fit.r2 = tss > 0 ? 1 - rss / tss : (rss == 0 ? 1 : 0);

  double covariance[kNumParams * kNumParams];
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.apply_loss_function = false;
  ceres::Covariance cov(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{p, p}};
  const bool have_covariance = summary.IsSolutionUsable() &&
                               cov.Compute(blocks, problem.get()) &&
                               cov.GetCovarianceBlock(p, p, covariance);
  const double q = core::StudentTQuantile(0.5 + options.confidence / 2,
                                          std::max(1, fit.n - kNumParams));
  const auto variance = [&](int i) {
    return have_covariance ? covariance[i * kNumParams + i] * variance_scale
                           : -1.0;
  };
  fit.y_inf = MakeParameter(p[0], variance(0), q);
  fit.y0 = MakeParameter(p[1], variance(1), q);
  fit.kappa = MakeParameter(p[2], variance(2), q);

  const bool at_edge =
      p[2] <= kappa_min * (1 + 1e-6) || p[2] >= kappa_max * (1 - 1e-6);
  if (!summary.IsSolutionUsable()) {
    fit.note = "the solver found no usable solution";
  } else if (!have_covariance) {
    fit.note = "the covariance is rank-deficient";
  } else if (at_edge) {
    fit.note = "kappa sits at the edge of the resolvable range [" +
               std::to_string(kappa_min) + ", " + std::to_string(kappa_max) +
               "]";
  } else if (!(fit.kappa.std_error < fit.kappa.value)) {
    fit.note = "kappa's relative standard error is 1 or more";
  }
  fit.identifiable = fit.note.empty();
  return fit;
}

}  // namespace volohm::tune
