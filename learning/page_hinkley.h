// The Page-Hinkley test for a drop in the mean of a stream (episode returns,
// say). With the running mean x̄_t, m_T = sum_t (x̄_t - x_t - delta); it alarms
// when m_T - min_{t<=T} m_t > lambda.
#pragma once

namespace volohm::learning {

struct PageHinkleyOptions {
  // With returns in {0, 1} at a mastered 90% success rate these keep a
  // stationary stream quiet (a failure adds about 0.8, a success takes 0.2
  // away), and a collapse to 0 alarms after about 7 observations.
  double delta = 0.1;   // tolerated drop per observation, >= 0
  double lambda = 5.0;  // alarm threshold, > 0
  void Validate() const;
};

class PageHinkley {
 public:
  explicit PageHinkley(const PageHinkleyOptions& options);

  // Adds one observation; returns true when the test alarms (and then restarts
  // itself).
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
