// The Page-Hinkley test for a drop in the mean of a stream (episode returns, say).
// With the running mean x̄_t, m_T = sum_t (x̄_t - x_t - delta); it alarms when
// m_T - min_{t<=T} m_t > lambda.
#pragma once

namespace volohm::learning {

struct PageHinkleyOptions {
  double delta = 0.05;  // tolerated drop per observation, >= 0
  double lambda = 3.0;  // alarm threshold, > 0
  void Validate() const;
};

class PageHinkley {
 public:
  explicit PageHinkley(const PageHinkleyOptions& options);

  // Adds one observation; returns true when the test alarms (and then restarts itself).
  bool Add(double x);
  void Reset();
  double statistic() const { return cumulative_ - minimum_; }

 private:
  PageHinkleyOptions options_;
  long count_ = 0;
  double mean_ = 0;
  double cumulative_ = 0;
  double minimum_ = 0;
};

}  // namespace volohm::learning
