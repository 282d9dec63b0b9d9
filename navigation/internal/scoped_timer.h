// Adds the wall time of its scope to a counter, in milliseconds: the worlds'
// compute profile (NavWorld::Timings, FlightWorld::Timings). Internal to
// navigation/.
#pragma once

#include <chrono>

namespace volohm::navigation::internal {

class ScopedTimer {
 public:
  explicit ScopedTimer(double& total_ms)
      : total_ms_(total_ms), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    total_ms_ += std::chrono::duration<double, std::milli>(
                     std::chrono::steady_clock::now() - start_)
                     .count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_ms_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace volohm::navigation::internal
