#include "learning/volitional_rule.h"

#include <algorithm>

#include "core/check.h"

namespace volohm::learning {

const core::EnumNames<VolitionalTrigger>& VolitionalTriggerNames() {
  static const auto* names = new core::EnumNames<VolitionalTrigger>{
      {"drop", VolitionalTrigger::kDrop},
      {"om-event", VolitionalTrigger::kOmEvent},
      {"both", VolitionalTrigger::kBoth}};
  return *names;
}

const core::EnumNames<VolitionalDecay>& VolitionalDecayNames() {
  static const auto* names = new core::EnumNames<VolitionalDecay>{
      {"multiplicative", VolitionalDecay::kMultiplicative},
      {"exponential", VolitionalDecay::kExponential}};
  return *names;
}

void VolitionalOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(floor) && floor >= 0 && floor <= 1,
      "volitional.floor = " << floor
                            << " is invalid; expected a value in [0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(spike) && spike >= floor && spike <= 1,
      "volitional.spike = " << spike << " is invalid; expected a value in "
                            << "[volitional.floor = " << floor << ", 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(factor) && factor > 0 && factor < 1,
      "volitional.factor = " << factor
                             << " is invalid; expected a value in (0, 1)");
  VOLOHM_THROW_UNLESS(
      std::isfinite(rate) && rate > 0,
      "volitional.rate = " << rate << " is invalid; expected a value > 0");
  VOLOHM_THROW_UNLESS(
      window > 0,
      "volitional.window = " << window << " is invalid; expected > 0 episodes");
  VOLOHM_THROW_UNLESS(
      std::isfinite(threshold),
      "volitional.threshold = " << threshold << " is invalid; expected finite");
  VOLOHM_THROW_UNLESS(refractory_episodes >= -1,
                      "volitional.refractory_episodes = "
                          << refractory_episodes
                          << " is invalid; expected -1 (until the floor) "
                          << "or a count >= 0");
}

VolitionalRule::VolitionalRule(const VolitionalOptions& options)
    : options_(options),
      epsilon_(options.floor),
      armed_(!options.arm_after_mastery) {
  options_.Validate();
}

void VolitionalRule::Spike() {
  epsilon_ = options_.spike;
  recovering_ = true;
  episodes_since_trigger_ = 0;
  steps_since_trigger_ = 0;
  ++triggers_;
}

bool VolitionalRule::InRefractory() const {
  if (!recovering_) return false;
  if (options_.refractory_episodes >= 0) {
    return episodes_since_trigger_ < options_.refractory_episodes;
  }
  return epsilon_ > options_.floor + 0.01 * (options_.spike - options_.floor);
}

void VolitionalRule::EndEpisode(const EpisodeOutcome& outcome) {
  if (recovering_) {
    ++episodes_since_trigger_;
    if (options_.decay == VolitionalDecay::kMultiplicative) {
      epsilon_ = std::max(options_.floor, epsilon_ * options_.factor);
    }
  }
  if (!armed_) return;
  window_returns_.push_back(outcome.episode_return);
  window_sum_ += outcome.episode_return;
  if (static_cast<int>(window_returns_.size()) > options_.window) {
    window_sum_ -= window_returns_.front();
    window_returns_.pop_front();
  }
  const bool drop_trigger = options_.trigger != VolitionalTrigger::kOmEvent;
  const bool full = static_cast<int>(window_returns_.size()) == options_.window;
  if (drop_trigger && full && !InRefractory() &&
      window_sum_ / options_.window < options_.threshold) {
    Spike();
  }
}

void VolitionalRule::OnOmEvent() {
  // One change is often reported as several events (its cells come into view
  // one by one): while still recovering from a spike, they do not re-spike.
  if (options_.trigger != VolitionalTrigger::kDrop && !InRefractory()) Spike();
}

void VolitionalRule::AfterUpdate(int /*state*/, double /*scaled_td_error*/) {
  if (!recovering_) return;
  ++steps_since_trigger_;
  epsilon_ =
      options_.floor +
      (options_.spike - options_.floor) *
          std::exp(-options_.rate * static_cast<double>(steps_since_trigger_));
}

}  // namespace volohm::learning
