#include "learning/vdbe_rule.h"

#include <numeric>

#include "core/check.h"

namespace volohm::learning {

void VdbeOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(sigma) && sigma > 0,
      "vdbe.sigma = " << sigma << " is invalid; expected a value > 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(initial_epsilon) && initial_epsilon >= 0 &&
          initial_epsilon <= 1,
      "vdbe.initial_epsilon = " << initial_epsilon
                                << " is invalid; expected a value in [0, 1]");
}

VdbeRule::VdbeRule(int num_states, int num_actions, const VdbeOptions& options)
    : options_(options), inverse_actions_(1.0 / num_actions) {
  options_.Validate();
  epsilon_.assign(num_states, options_.initial_epsilon);
}

double VdbeRule::epsilon() const {
  return std::accumulate(epsilon_.begin(), epsilon_.end(), 0.0) /
         static_cast<double>(epsilon_.size());
}

void VdbeRule::AfterUpdate(int state, double scaled_td_error) {
  const double e = std::exp(-std::fabs(scaled_td_error) / options_.sigma);
  const double f = (1 - e) / (1 + e);
  epsilon_[state] =
      inverse_actions_ * f + (1 - inverse_actions_) * epsilon_[state];
}

}  // namespace volohm::learning
