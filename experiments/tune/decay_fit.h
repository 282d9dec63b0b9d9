// Robust fits of an exponential settling curve to one post-event trace:
//
//   y(t) = y_inf + (y_0 - y_inf) * exp(-kappa * t)
//
// for the policy entropy (it decays) and the return (it recovers) after an Om
// event. kappa is the rate at which the learner itself settles, per episode
// when t counts episodes. Ceres minimises a Huber loss of the residuals scaled
// by a robust noise estimate (1.4826 x the median absolute residual, taken
// first from a least-squares start, then once more from the robust fit).
// Standard errors are Huber's M-estimator ones: ceres::Covariance of the
// scaled residuals times the sandwich factor; intervals use Student's t with
// n - 3 degrees of freedom. Ceres stays inside the .cc file.
#pragma once

#include <string>
#include <vector>

#include "core/statistics.h"

namespace volohm::tune {

struct DecayFitOptions {
  // Huber's constant in units of the robust noise scale (1.345: 95% efficiency
  // under Gaussian noise).
  double huber_k = 1.345;
  int min_points = 8;        // fewer points: InputError
  double confidence = 0.95;  // of the reported intervals
  int max_iterations = 100;  // Ceres iterations
  // Throws InputError naming the field, its value and the rule.
  void Validate() const;
};

struct FittedParameter {
  double value = 0;
  double std_error = 0;  // +inf when the covariance could not be computed
  core::Interval ci;     // at DecayFitOptions::confidence
  bool Covers(double truth) const {
    return ci.low <= truth && truth <= ci.high;
  }
};

struct DecayFit {
  FittedParameter y0;
  FittedParameter y_inf;
  FittedParameter kappa;
  int n = 0;         // points fitted
  double sigma = 0;  // the residual SD implied by the Huber fit
  double r2 = 0;     // 1 - RSS / TSS on the raw residuals
  int outliers = 0;  // residuals beyond Huber's constant
  // False when the trace shows no decay the data can resolve: the covariance
  // is rank-deficient, kappa sits at the edge of its search range, or its
  // relative standard error is 1 or more. Such fits are reported, never used
  // as rates.
  bool identifiable = false;
  std::string note;  // why a fit is not identifiable; empty otherwise
  double Predict(double t) const;
};

// Fits `y` observed at times `t` (same length, finite, at least
// options.min_points, not all at one time). Throws InputError otherwise;
// `source` names the trace in that message.
DecayFit FitDecay(const std::vector<double>& t, const std::vector<double>& y,
                  const DecayFitOptions& options, const std::string& source);

}  // namespace volohm::tune
