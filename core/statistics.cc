#include "core/statistics.h"

#include <algorithm>
#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/check.h"

namespace volohm::core {
namespace {

void RequireFinite(const std::vector<double>& x, const char* what,
                   size_t min_size) {
  VOLOHM_THROW_UNLESS(x.size() >= min_size, what << " needs at least "
                                                 << min_size << " values; got "
                                                 << x.size());
  for (const double v : x) {
    VOLOHM_THROW_UNLESS(std::isfinite(v),
                        what << " got a non-finite value " << v);
  }
}

double SumOfSquares(const std::vector<double>& x, double mean) {
  double ss = 0;
  for (const double v : x) ss += (v - mean) * (v - mean);
  return ss;
}

double TwoSidedTP(double t, double df) {
  if (!std::isfinite(t))
    return std::isnan(t) ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  const boost::math::students_t dist(df);
  return 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

}  // namespace

double Mean(const std::vector<double>& x) {
  RequireFinite(x, "mean", 1);
  return std::accumulate(x.begin(), x.end(), 0.0) /
         static_cast<double>(x.size());
}

double StandardDeviation(const std::vector<double>& x, int ddof) {
  VOLOHM_THROW_UNLESS(ddof >= 0,
                      "ddof = " << ddof << " is invalid; expected >= 0");
  RequireFinite(x, "standard deviation", static_cast<size_t>(ddof) + 1);
  return std::sqrt(SumOfSquares(x, Mean(x)) /
                   static_cast<double>(x.size() - ddof));
}

double Median(std::vector<double> x) {
  RequireFinite(x, "median", 1);
  const size_t n = x.size();
  std::nth_element(x.begin(), x.begin() + n / 2, x.end());
  const double upper = x[n / 2];
  if (n % 2 == 1) return upper;
  const double lower = *std::max_element(x.begin(), x.begin() + n / 2);
  return 0.5 * (lower + upper);
}

double InterquartileMean(std::vector<double> x) {
  RequireFinite(x, "interquartile mean", 1);
  // Two selections instead of a sort: the values below x[cut] and above x[n -
  // cut - 1] go.
  const size_t n = x.size(), cut = n / 4;
  if (cut > 0) {
    std::nth_element(x.begin(), x.begin() + cut, x.end());
    std::nth_element(x.begin() + cut, x.end() - cut - 1, x.end());
  }
  return std::accumulate(x.begin() + cut, x.end() - cut, 0.0) /
         static_cast<double>(n - 2 * cut);
}

double InterquartileMeanOfSorted(const std::vector<double>& sorted) {
  VOLOHM_THROW_UNLESS(!sorted.empty(),
                      "interquartile mean needs at least 1 value; got 0");
  const size_t n = sorted.size(), cut = n / 4;
  return std::accumulate(sorted.begin() + cut, sorted.end() - cut, 0.0) /
         static_cast<double>(n - 2 * cut);
}

Interval BootstrapCi(
    const std::vector<double>& x,
    const std::function<double(const std::vector<double>&)>& statistic,
    int resamples, double confidence, Rng& rng) {
  RequireFinite(x, "bootstrap", 1);
  VOLOHM_THROW_UNLESS(
      resamples >= 10,
      "bootstrap resamples = " << resamples << " is invalid; expected >= 10");
  VOLOHM_THROW_UNLESS(confidence > 0 && confidence < 1,
                      "bootstrap confidence = "
                          << confidence << " is invalid; expected (0, 1)");
  std::vector<double> sorted(x);
  std::sort(sorted.begin(), sorted.end());
  const auto n = static_cast<uint32_t>(x.size());
  std::vector<double> estimates(resamples);
  std::vector<uint32_t> counts(n);
  std::vector<double> draw(n);
  for (double& estimate : estimates) {
    std::fill(counts.begin(), counts.end(), 0);
    for (uint32_t i = 0; i < n; ++i) ++counts[rng.UniformInt(n)];
    size_t k = 0;
    for (uint32_t i = 0; i < n; ++i) {
      for (uint32_t c = 0; c < counts[i]; ++c) draw[k++] = sorted[i];
    }
    estimate = statistic(draw);
  }
  std::sort(estimates.begin(), estimates.end());
  // Linear interpolation between order statistics (numpy.percentile's default).
  const auto quantile = [&](double q) {
    const double pos = q * (resamples - 1);
    const auto lo = static_cast<size_t>(std::floor(pos));
    const size_t hi = std::min(lo + 1, estimates.size() - 1);
    return estimates[lo] + (pos - lo) * (estimates[hi] - estimates[lo]);
  };
  const double tail = (1 - confidence) / 2;
  return {quantile(tail), quantile(1 - tail)};
}

TTestResult StudentTTest(const std::vector<double>& a,
                         const std::vector<double>& b) {
  RequireFinite(a, "Student t-test (sample a)", 2);
  RequireFinite(b, "Student t-test (sample b)", 2);
  const double na = a.size(), nb = b.size();
  const double ma = Mean(a), mb = Mean(b);
  const double df = na + nb - 2;
  const double pooled = (SumOfSquares(a, ma) + SumOfSquares(b, mb)) / df;
  TTestResult r;
  r.df = df;
  r.t = (ma - mb) / std::sqrt(pooled * (1 / na + 1 / nb));
  r.p = TwoSidedTP(r.t, df);
  return r;
}

TTestResult WelchTTest(const std::vector<double>& a,
                       const std::vector<double>& b) {
  RequireFinite(a, "Welch t-test (sample a)", 2);
  RequireFinite(b, "Welch t-test (sample b)", 2);
  const double na = a.size(), nb = b.size();
  const double ma = Mean(a), mb = Mean(b);
  const double va = SumOfSquares(a, ma) / (na - 1) / na;
  const double vb = SumOfSquares(b, mb) / (nb - 1) / nb;
  TTestResult r;
  r.t = (ma - mb) / std::sqrt(va + vb);
  r.df = (va + vb) * (va + vb) / (va * va / (na - 1) + vb * vb / (nb - 1));
  r.p = TwoSidedTP(r.t, r.df);
  return r;
}

double StudentTQuantile(double probability, double dof) {
  VOLOHM_THROW_UNLESS(
      probability > 0 && probability < 1,
      "a quantile's probability must lie in (0, 1), got " << probability);
  VOLOHM_THROW_UNLESS(dof > 0, "Student's t needs dof > 0, got " << dof);
  if (std::isinf(dof))
    return boost::math::quantile(boost::math::normal(), probability);
  return boost::math::quantile(boost::math::students_t(dof), probability);
}

double CohensD(const std::vector<double>& a, const std::vector<double>& b) {
  RequireFinite(a, "Cohen's d (sample a)", 2);
  RequireFinite(b, "Cohen's d (sample b)", 2);
  const double ma = Mean(a), mb = Mean(b);
  const double pooled = (SumOfSquares(a, ma) + SumOfSquares(b, mb)) /
                        static_cast<double>(a.size() + b.size() - 2);
  return (ma - mb) / std::sqrt(pooled);
}

MannWhitneyResult MannWhitneyU(const std::vector<double>& a,
                               const std::vector<double>& b) {
  RequireFinite(a, "Mann-Whitney U (sample a)", 1);
  RequireFinite(b, "Mann-Whitney U (sample b)", 1);
  const double na = a.size(), nb = b.size(), n = na + nb;
  // Midranks of the pooled sample, and the tie term sum(t^3 - t).
  std::vector<std::pair<double, int>> pooled;
  pooled.reserve(a.size() + b.size());
  for (const double v : a) pooled.push_back({v, 0});
  for (const double v : b) pooled.push_back({v, 1});
  std::sort(pooled.begin(), pooled.end());
  double rank_sum_a = 0, tie_term = 0;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double midrank = 0.5 * static_cast<double>(i + 1 + j);
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    for (size_t k = i; k < j; ++k) {
      if (pooled[k].second == 0) rank_sum_a += midrank;
    }
    i = j;
  }
  MannWhitneyResult r;
  r.u = rank_sum_a - na * (na + 1) / 2;
  r.prob_a_less = 1 - r.u / (na * nb);
  const double mu = na * nb / 2;
  r.variance = n > 1 ? na * nb / 12 * ((n + 1) - tie_term / (n * (n - 1))) : 0;
  const double sigma = std::sqrt(r.variance);
  if (sigma == 0) {
    r.p = 1;
    return r;
  }
  const double u_max = std::max(r.u, na * nb - r.u);
  const double z = (u_max - mu - 0.5) / sigma;
  const boost::math::normal normal;
  r.p = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(normal, z)));
  return r;
}

MannWhitneyResult VanElterenTest(const Strata<std::vector<double>>& strata) {
  double statistic = 0, variance = 0, less = 0, pairs = 0;
  for (const auto& [a, b] : strata) {
    if (a.empty() || b.empty()) continue;
    const MannWhitneyResult s = MannWhitneyU(a, b);
    const double na = a.size(), nb = b.size();
    const double w = 1 / (na + nb + 1);
    statistic += w * (s.u - na * nb / 2);
    variance += w * w * s.variance;
    less += s.prob_a_less * na * nb;
    pairs += na * nb;
  }
  MannWhitneyResult r;
  r.u = statistic;
  r.variance = variance;
  r.prob_a_less = pairs > 0 ? less / pairs : NAN;
  if (variance <= 0) return r;
  const double z = std::abs(statistic) / std::sqrt(variance);
  const boost::math::normal normal;
  r.p = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(normal, z)));
  return r;
}

void CensoredSample::Validate() const {
  VOLOHM_THROW_UNLESS(time.size() == observed.size(),
                      "censored sample has "
                          << time.size() << " times but " << observed.size()
                          << " event flags; expected equal counts");
  for (const double t : time) {
    VOLOHM_THROW_UNLESS(
        std::isfinite(t) && t >= 0,
        "censored sample time " << t << " is invalid; expected finite >= 0");
  }
}

KaplanMeierCurve KaplanMeier(const CensoredSample& sample) {
  sample.Validate();
  std::map<double, std::pair<int, int>> by_time;  // time -> (events, censored)
  for (size_t i = 0; i < sample.time.size(); ++i) {
    auto& counts = by_time[sample.time[i]];
    (sample.observed[i] ? counts.first : counts.second) += 1;
  }
  KaplanMeierCurve curve;
  curve.median = std::numeric_limits<double>::infinity();
  int at_risk = static_cast<int>(sample.time.size());
  double survival = 1;
  for (const auto& [time, counts] : by_time) {
    SurvivalStep step;
    step.time = time;
    step.at_risk = at_risk;
    step.events = counts.first;
    step.censored = counts.second;
    if (at_risk > 0)
      survival *= 1.0 - static_cast<double>(counts.first) / at_risk;
    step.survival = survival;
    if (survival <= 0.5 && !std::isfinite(curve.median)) curve.median = time;
    curve.steps.push_back(step);
    at_risk -= counts.first + counts.second;
  }
  return curve;
}

namespace {

// One stratum's observed and expected events of sample a, and the variance.
struct LogRankTerms {
  double observed_a = 0;
  double expected_a = 0;
  double variance = 0;
};

LogRankTerms LogRankTermsOf(const CensoredSample& a, const CensoredSample& b) {
  a.Validate();
  b.Validate();
  // time -> (events a, events b, leaving a, leaving b)
  std::map<double, std::array<int, 4>> by_time;
  for (size_t i = 0; i < a.time.size(); ++i) {
    auto& c = by_time[a.time[i]];
    c[0] += a.observed[i] ? 1 : 0;
    c[2] += 1;
  }
  for (size_t i = 0; i < b.time.size(); ++i) {
    auto& c = by_time[b.time[i]];
    c[1] += b.observed[i] ? 1 : 0;
    c[3] += 1;
  }
  double at_risk_a = a.time.size(), at_risk_b = b.time.size();
  LogRankTerms t;
  for (const auto& [time, c] : by_time) {
    const double d = c[0] + c[1];
    const double n = at_risk_a + at_risk_b;
    if (d > 0 && n > 0) {
      t.observed_a += c[0];
      t.expected_a += d * at_risk_a / n;
      if (n > 1)
        t.variance += d * (at_risk_a / n) * (at_risk_b / n) * (n - d) / (n - 1);
    }
    at_risk_a -= c[2];
    at_risk_b -= c[3];
  }
  return t;
}

LogRankResult LogRankFrom(const LogRankTerms& t) {
  LogRankResult r;
  r.observed_a = t.observed_a;
  r.expected_a = t.expected_a;
  if (t.variance <= 0) return r;
  r.chi_squared = (t.observed_a - t.expected_a) *
                  (t.observed_a - t.expected_a) / t.variance;
  const boost::math::chi_squared dist(1);
  r.p = boost::math::cdf(boost::math::complement(dist, r.chi_squared));
  return r;
}

}  // namespace

LogRankResult LogRankTest(const CensoredSample& a, const CensoredSample& b) {
  return LogRankFrom(LogRankTermsOf(a, b));
}

LogRankResult StratifiedLogRankTest(const Strata<CensoredSample>& strata) {
  LogRankTerms sum;
  for (const auto& [a, b] : strata) {
    const LogRankTerms t = LogRankTermsOf(a, b);
    sum.observed_a += t.observed_a;
    sum.expected_a += t.expected_a;
    sum.variance += t.variance;
  }
  return LogRankFrom(sum);
}

}  // namespace volohm::core
