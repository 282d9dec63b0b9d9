#include "experiments/tune/response_surface.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/check.h"
#include "experiments/tune/internal/quiet_ceres.h"

namespace volohm::tune {
namespace {

constexpr int kNumParams = 3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The model's value at `x`; p = {a, b, c} or {c, g, h}.
template <typename T>
T Model(SurfaceModel model, const T* p, double x, double center) {
  if (model == SurfaceModel::kInverseLinear) {
    return p[0] / T(x) + p[1] * T(x) + p[2];
  }
  const T u = T(std::log(x) - center);
  return p[0] + p[1] * u + p[2] * u * u / T(2);
}

struct GroupResidual {
  GroupResidual(SurfaceModel model, double x, double mean, double sqrt_weight,
                double center)
      : model(model),
        x(x),
        mean(mean),
        sqrt_weight(sqrt_weight),
        center(center) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    residual[0] = (T(mean) - Model(model, p, x, center)) * T(sqrt_weight);
    return true;
  }
  SurfaceModel model;
  double x, mean, sqrt_weight, center;
};

// Weights n / variance, the variance floored at a quarter of the pooled one.
void Weigh(std::vector<SurfaceGroup>& groups) {
  double ss = 0;
  int dof = 0;
  for (const auto& g : groups) {
    if (g.n < 2) continue;
    ss += g.sd * g.sd * (g.n - 1);
    dof += g.n - 1;
  }
  double pooled = dof > 0 ? ss / dof : 0;
  if (!(pooled > 0)) pooled = 1;  // every group constant: equal weights
  for (auto& g : groups) {
    const double variance =
        g.n < 2 ? pooled : std::max(g.sd * g.sd, pooled / 4);
    g.weight = g.n / variance;
  }
}

// The unconstrained weighted linear least-squares solution (both models are
// linear in their parameters), as a starting point.
std::vector<double> LinearStart(SurfaceModel model,
                                const std::vector<SurfaceGroup>& groups,
                                double center) {
  Eigen::MatrixXd a(groups.size(), kNumParams);
  Eigen::VectorXd b(groups.size());
  for (size_t i = 0; i < groups.size(); ++i) {
    const double w = std::sqrt(groups[i].weight);
    const double x = groups[i].x;
    if (model == SurfaceModel::kInverseLinear) {
      a.row(i) << w / x, w * x, w;
    } else {
      const double u = std::log(x) - center;
      a.row(i) << w, w * u, w * u * u / 2;
    }
    b(i) = w * groups[i].mean;
  }
  const Eigen::VectorXd s = a.colPivHouseholderQr().solve(b);
  return {s(0), s(1), s(2)};
}

// The minimiser of the fitted model in ln x, its variance by the delta
// method, and whether it exists (a positive curvature term).
struct LogMinimiser {
  bool exists = false;
  double log_x = 0;
  double variance = 0;
};

LogMinimiser Minimise(SurfaceModel model, const std::vector<double>& p,
                      const double* cov, double center) {
  LogMinimiser m;
  const auto c = [&](int i, int j) { return cov[i * kNumParams + j]; };
  if (model == SurfaceModel::kInverseLinear) {
    const double a = p[0], b = p[1];
    if (!(a > 0 && b > 0)) return m;
    m.exists = true;
    m.log_x = 0.5 * (std::log(a) - std::log(b));
    // d ln x* / da = 1 / (2a), d ln x* / db = -1 / (2b).
    const double ga = 0.5 / a, gb = -0.5 / b;
    m.variance = ga * ga * c(0, 0) + gb * gb * c(1, 1) + 2 * ga * gb * c(0, 1);
    return m;
  }
  const double g = p[1], h = p[2];
  if (!(h > 0)) return m;
  m.exists = true;
  m.log_x = center - g / h;
  // d u* / dg = -1 / h, d u* / dh = g / h^2.
  const double dg = -1 / h, dh = g / (h * h);
  m.variance = dg * dg * c(1, 1) + dh * dh * c(2, 2) + 2 * dg * dh * c(1, 2);
  return m;
}

}  // namespace

const char* SurfaceModelName(SurfaceModel model) {
  return model == SurfaceModel::kInverseLinear ? "inverse-linear"
                                               : "log-quadratic";
}

SurfaceModel ParseSurfaceModel(const std::string& text) {
  if (text == "inverse-linear") return SurfaceModel::kInverseLinear;
  if (text == "log-quadratic") return SurfaceModel::kLogQuadratic;
  VOLOHM_THROW_UNLESS(false, "unknown surface model '"
                                 << text
                                 << "'; expected inverse-linear or "
                                    "log-quadratic");
  return SurfaceModel::kInverseLinear;
}

void SurfaceOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      confidence > 0 && confidence < 1,
      "surface fit: confidence must lie in (0, 1), got " << confidence);
}

std::vector<SurfaceGroup> GroupSurfacePoints(
    const std::vector<SurfacePoint>& points) {
  std::map<double, std::vector<const SurfacePoint*>> by_x;
  for (const auto& p : points) by_x[p.x].push_back(&p);
  std::vector<SurfaceGroup> groups;
  for (const auto& [x, runs] : by_x) {
    SurfaceGroup g;
    g.x = x;
    g.n = static_cast<int>(runs.size());
    std::vector<double> costs;
    for (const auto* r : runs) {
      costs.push_back(r->cost);
      g.censored += r->censored;
    }
    g.mean = core::Mean(costs);
    g.sd = g.n > 1 ? core::StandardDeviation(costs) : 0;
    groups.push_back(g);
  }
  return groups;
}

double SurfaceFit::Predict(double x) const {
  return Model(model, params.data(), x, center);
}

SurfaceFit FitResponseSurface(const std::vector<SurfacePoint>& points,
                              const SurfaceOptions& options,
                              const std::string& source) {
  options.Validate();
  tune::internal::QuietCeresLogging();
  SurfaceFit fit;
  fit.model = options.model;
  fit.names = options.model == SurfaceModel::kInverseLinear
                  ? std::vector<std::string>{"a", "b", "c"}
                  : std::vector<std::string>{"c", "g", "h"};
  for (size_t i = 0; i < points.size(); ++i) {
    VOLOHM_THROW_UNLESS(std::isfinite(points[i].x) && points[i].x > 0,
                        source << ": run " << i << " has meta-parameter x = "
                               << points[i].x << "; expected a finite x > 0");
    VOLOHM_THROW_UNLESS(std::isfinite(points[i].cost),
                        source << ": run " << i << " (x = " << points[i].x
                               << ") has a non-finite cost");
    fit.censored += points[i].censored;
  }
  fit.runs = static_cast<int>(points.size());
  VOLOHM_THROW_UNLESS(fit.runs == 0 || fit.censored < fit.runs,
                      source << ": every one of the " << fit.runs
                             << " runs is censored: they bound the recovery "
                                "cost from below only, so no surface can be "
                                "fitted");
  fit.groups = GroupSurfacePoints(points);
  VOLOHM_THROW_UNLESS(
      fit.groups.size() > kNumParams,
      source << ": a surface fit needs at least " << kNumParams + 1
             << " distinct meta-parameter values, got " << fit.groups.size());
  Weigh(fit.groups);
  for (const auto& g : fit.groups) fit.center += std::log(g.x);
  fit.center /= fit.groups.size();

  std::vector<double> p = LinearStart(options.model, fit.groups, fit.center);
  // Bounded parameters: a, b (inverse-linear) or h (log-quadratic) >= 0.
  const std::vector<int> bounded = options.model == SurfaceModel::kInverseLinear
                                       ? std::vector<int>{0, 1}
                                       : std::vector<int>{2};
  for (const int i : bounded) p[i] = std::max(p[i], 1e-9);
  ceres::Problem problem;
  for (const auto& g : fit.groups) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<GroupResidual, 1, kNumParams>(
            new GroupResidual(options.model, g.x, g.mean, std::sqrt(g.weight),
                              fit.center)),
        nullptr, p.data());
  }
  for (const int i : bounded) problem.SetParameterLowerBound(p.data(), i, 0);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.logging_type = ceres::SILENT;
  solver.max_num_iterations = 200;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  VOLOHM_THROW_UNLESS(
      summary.IsSolutionUsable(),
      source << ": the surface fit failed: " << summary.message);
  fit.params = p;

  // Fit quality on the group means.
  double wss = 0, wsum = 0, wmean = 0;
  for (const auto& g : fit.groups) wmean += g.weight * g.mean;
  for (const auto& g : fit.groups) wsum += g.weight;
  wmean /= wsum;
  double wtss = 0;
  for (auto& g : fit.groups) {
    g.fitted = fit.Predict(g.x);
    g.residual = g.mean - g.fitted;
    wss += g.weight * g.residual * g.residual;
    wtss += g.weight * (g.mean - wmean) * (g.mean - wmean);
  }
  const int dof = static_cast<int>(fit.groups.size()) - kNumParams;
  fit.chi2_dof = wss / dof;
  fit.r2 = wtss > 0 ? 1 - wss / wtss : 1;

  double cov[kNumParams * kNumParams];
  std::fill(cov, cov + kNumParams * kNumParams, kNaN);
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {p.data(), p.data()}};
  const bool have_covariance =
      covariance.Compute(blocks, &problem) &&
      covariance.GetCovarianceBlock(p.data(), p.data(), cov);
  const double scale = std::max(1.0, fit.chi2_dof);
  for (double& c : cov) c *= scale;
  for (int i = 0; i < kNumParams; ++i) {
    fit.std_errors.push_back(have_covariance
                                 ? std::sqrt(cov[i * kNumParams + i])
                                 : std::numeric_limits<double>::infinity());
  }

  const double x_min = fit.groups.front().x, x_max = fit.groups.back().x;
  const LogMinimiser m = Minimise(options.model, p, cov, fit.center);
  fit.optimum_ci = {kNaN, kNaN};
  if (!m.exists) {
    // No curvature: the model is monotone over x, so its minimum over the
    // range is at an edge.
    fit.optimum = fit.Predict(x_min) <= fit.Predict(x_max) ? x_min : x_max;
    fit.note =
        std::string("the fitted ") +
        (options.model == SurfaceModel::kInverseLinear ? (p[0] > 0 ? "b" : "a")
                                                       : "h") +
        " sits at its bound 0: the model has no interior minimum, and "
        "the best swept value is the range's edge";
  } else {
    const double x_star = std::exp(m.log_x);
    fit.optimum = std::clamp(x_star, x_min, x_max);
    if (x_star <= x_min || x_star >= x_max) {
      fit.note = "the model's minimiser " + std::to_string(x_star) +
                 " lies outside the swept range [" + std::to_string(x_min) +
                 ", " + std::to_string(x_max) + "]; the optimum is the edge";
    } else if (!have_covariance || !(m.variance >= 0)) {
      fit.note = "the covariance is rank-deficient: no interval";
    } else {
      fit.interior = true;
      const double q =
          core::StudentTQuantile(0.5 + options.confidence / 2, dof);
      const double se = std::sqrt(m.variance);
      fit.optimum_ci = {std::exp(m.log_x - q * se), std::exp(m.log_x + q * se)};
    }
  }
  fit.optimum_cost = fit.Predict(fit.optimum);
  return fit;
}

}  // namespace volohm::tune
