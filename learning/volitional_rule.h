// The paper's volitional rule: on an Om event (a performance drop, or a map
// change signalled from outside) epsilon spikes, then decays back to its floor.
#pragma once

#include <deque>

#include "core/serialize.h"
#include "learning/exploration_rule.h"

namespace volohm::learning {

enum class VolitionalTrigger {
  kDrop,  // mean return of the last `window` episodes < `threshold` (the paper,
          // the script)
  kOmEvent,  // only an Om event signalled from outside (the map's change
             // detector)
  kBoth,
};

enum class VolitionalDecay {
  kMultiplicative,  // epsilon <- max(floor, epsilon * factor) after every
                    // episode (the script)
  kExponential,  // epsilon(t) = floor + (spike - floor) * exp(-rate * t), t in
                 // steps
};

// Their names in a config, in the order messages list them.
const core::EnumNames<VolitionalTrigger>& VolitionalTriggerNames();
const core::EnumNames<VolitionalDecay>& VolitionalDecayNames();

struct VolitionalOptions {
  double spike = 1.0;
  double floor = 0.1;  // also the baseline epsilon before any trigger
  VolitionalDecay decay = VolitionalDecay::kMultiplicative;
  double factor = 0.95;  // per episode (multiplicative)
  double rate = 0.005;   // per environment step (exponential)
  VolitionalTrigger trigger = VolitionalTrigger::kDrop;
  int window = 5;          // episodes in the drop detector's window
  double threshold = 0.2;  // mean return below which the detector fires
  // Episodes after a trigger during which neither the drop detector nor an Om
  // event can fire again. -1: until epsilon is back within 1% of the
  // spike-to-floor range above the floor.
  int refractory_episodes = -1;
  // When true, the drop detector arms only once the learner has mastered its
  // task: before mastery there is no performance to drop from. When false it is
  // armed from the start.
  bool arm_after_mastery = true;

  void Validate() const;
};

class VolitionalRule final : public ExplorationRule {
 public:
  explicit VolitionalRule(const VolitionalOptions& options);

  std::string name() const override { return "volitional"; }
  std::unique_ptr<ExplorationRule> Clone() const override {
    return std::make_unique<VolitionalRule>(*this);
  }
  double epsilon() const override { return epsilon_; }
  void EndEpisode(const EpisodeOutcome& outcome) override;
  void OnOmEvent() override;
  void OnMastery() override { armed_ = true; }
  bool per_step() const override {
    return options_.decay == VolitionalDecay::kExponential;
  }
  double StepEpsilon(int /*state*/) const override { return epsilon_; }
  void AfterUpdate(int state, double scaled_td_error) override;
  int triggers() const override { return triggers_; }

 private:
  void Spike();
  bool InRefractory() const;

  VolitionalOptions options_;
  double epsilon_;
  bool armed_;
  bool recovering_ = false;
  int episodes_since_trigger_ = 0;
  long steps_since_trigger_ = 0;
  int triggers_ = 0;
  std::deque<double> window_returns_;
  double window_sum_ = 0;
};

}  // namespace volohm::learning
