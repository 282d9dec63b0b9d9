// An exploration rule sets the epsilon of epsilon-greedy action selection, and
// may adapt it from what the learner experiences. Rules with `per_step()` true
// are asked for epsilon before every action and told every TD error; the others
// are consulted once per episode, which keeps the step loop free of virtual
// calls.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"

namespace volohm::learning {

// What an episode runs with: its epsilon (state-independent rules) and learning
// rate.
struct EpisodeSettings {
  double epsilon = 0;
  double alpha = 0;
};

struct EpisodeOutcome {
  double episode_return = 0;
  int steps = 0;
};

class ExplorationRule {
 public:
  virtual ~ExplorationRule() = default;

  virtual std::string name() const = 0;

  // A copy in the same state (an agent forked from a pre-trained one).
  virtual std::unique_ptr<ExplorationRule> Clone() const = 0;

  // Epsilon for the actions of the current episode (state-independent rules).
  virtual double epsilon() const = 0;

  // Called at the start of every episode, once: the rule may draw from `rng`
  // (random) or change the learner's base rate `alpha` (ph-reset).
  virtual EpisodeSettings BeginEpisode(core::Rng& /*rng*/, double alpha) {
    return {epsilon(), alpha};
  }
  virtual void EndEpisode(const EpisodeOutcome& /*outcome*/) {}

  // An Om event signalled from outside the learner: the world model saw the map
  // change.
  virtual void OnOmEvent() {}
  // The same, with the states near the change (the map's event knows where
  // it happened). Rules without a notion of place treat it as OnOmEvent().
  virtual void OnOmEventAt(const std::vector<int>& /*states*/) { OnOmEvent(); }

  // The learner has mastered its task: performance-drop detectors may arm now.
  virtual void OnMastery() {}

  // Per-step rules (VDBE, exponential-time decay).
  virtual bool per_step() const { return false; }
  virtual double StepEpsilon(int /*state*/) const { return epsilon(); }
  // `scaled_td_error` is alpha * (target - Q(s, a)) of the update just made in
  // `state`.
  virtual void AfterUpdate(int /*state*/, double /*scaled_td_error*/) {}

  // How often the rule's detector has fired (volitional spikes, Page-Hinkley
  // alarms).
  virtual int triggers() const { return 0; }
};

}  // namespace volohm::learning
