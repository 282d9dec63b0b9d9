#include "learning/simple_rules.h"

#include "core/check.h"

namespace volohm::learning {

void FixedEpsilonOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(epsilon) && epsilon >= 0 && epsilon <= 1,
      "fixed.epsilon = " << epsilon
                         << " is invalid; expected a value in [0, 1]");
}

FixedEpsilonRule::FixedEpsilonRule(const FixedEpsilonOptions& options)
    : options_(options) {
  options_.Validate();
}

void RandomEpsilonOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(low) && low >= 0 && low <= 1,
      "random.low = " << low << " is invalid; expected a value in [0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(high) && high >= low && high <= 1,
      "random.high = " << high
                       << " is invalid; expected a value in [random.low = "
                       << low << ", 1]");
}

RandomEpsilonRule::RandomEpsilonRule(const RandomEpsilonOptions& options)
    : options_(options), epsilon_(options.low) {
  options_.Validate();
}

}  // namespace volohm::learning
