#include "learning/ph_reset_rule.h"

#include <algorithm>

#include "core/check.h"

namespace volohm::learning {

void PhResetOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(epsilon_floor) && epsilon_floor >= 0 && epsilon_floor <= 1,
      "ph-reset.epsilon_floor = " << epsilon_floor
                                  << " is invalid; expected a value in [0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(initial_epsilon) && initial_epsilon >= epsilon_floor &&
          initial_epsilon <= 1,
      "ph-reset.initial_epsilon = " << initial_epsilon
                                    << " is invalid; expected a value in "
                                    << "[epsilon_floor, 1]");
  VOLOHM_THROW_UNLESS(std::isfinite(epsilon_factor) && epsilon_factor > 0 &&
                          epsilon_factor <= 1,
                      "ph-reset.epsilon_factor = "
                          << epsilon_factor
                          << " is invalid; expected a value in (0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(alpha_factor) && alpha_factor > 0 && alpha_factor <= 1,
      "ph-reset.alpha_factor = " << alpha_factor
                                 << " is invalid; expected a value in (0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(alpha_floor) && alpha_floor > 0 && alpha_floor <= 1,
      "ph-reset.alpha_floor = " << alpha_floor
                                << " is invalid; expected a value in (0, 1]");
  test.Validate();
}

PhResetRule::PhResetRule(const PhResetOptions& options)
    : options_(options),
      test_(options.test),
      epsilon_(options.initial_epsilon) {
  options_.Validate();
}

void PhResetRule::EndEpisode(const EpisodeOutcome& outcome) {
  if (test_.Add(outcome.episode_return)) {
    epsilon_ = options_.initial_epsilon;
    alpha_scale_ = 1.0;
    ++triggers_;
    return;
  }
  epsilon_ =
      std::max(options_.epsilon_floor, epsilon_ * options_.epsilon_factor);
  alpha_scale_ *= options_.alpha_factor;
}

EpisodeSettings PhResetRule::BeginEpisode(core::Rng& /*rng*/, double alpha) {
  return {epsilon_, std::max(std::min(alpha, options_.alpha_floor),
                             alpha * alpha_scale_)};
}

}  // namespace volohm::learning
