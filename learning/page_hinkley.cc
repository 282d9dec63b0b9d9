#include "learning/page_hinkley.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace volohm::learning {

void PageHinkleyOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(delta) && delta >= 0,
      "ph.delta = " << delta << " is invalid; expected a value >= 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(lambda) && lambda > 0,
      "ph.lambda = " << lambda << " is invalid; expected a value > 0");
}

PageHinkley::PageHinkley(const PageHinkleyOptions& options)
    : options_(options) {
  options_.Validate();
}

void PageHinkley::Reset() {
  count_ = 0;
  mean_ = 0;
  cumulative_ = 0;
  minimum_ = 0;
}

bool PageHinkley::Add(double x) {
  ++count_;
  mean_ += (x - mean_) / static_cast<double>(count_);
  cumulative_ += mean_ - x - options_.delta;
  minimum_ = std::min(minimum_, cumulative_);
  if (cumulative_ - minimum_ > options_.lambda) {
    Reset();
    return true;
  }
  return false;
}

}  // namespace volohm::learning
