// Page-Hinkley reset: epsilon and the learning rate decay per episode; when a
// Page-Hinkley test on episode returns detects a drop, both are reset to their
// initial values. Q is kept.
#pragma once

#include "learning/exploration_rule.h"
#include "learning/page_hinkley.h"

namespace volohm::learning {

struct PhResetOptions {
  double initial_epsilon = 1.0;
  double epsilon_floor = 0.1;
  double epsilon_factor = 0.95;  // per episode
  double alpha_factor =
      0.99;                  // per episode, applied to the learner's base alpha
  double alpha_floor = 0.1;  // the decayed alpha never goes below this
  PageHinkleyOptions test;
  void Validate() const;
};

class PhResetRule final : public ExplorationRule {
 public:
  explicit PhResetRule(const PhResetOptions& options);

  std::string name() const override { return "ph-reset"; }
  std::unique_ptr<ExplorationRule> Clone() const override {
    return std::make_unique<PhResetRule>(*this);
  }
  double epsilon() const override { return epsilon_; }
  void EndEpisode(const EpisodeOutcome& outcome) override;
  EpisodeSettings BeginEpisode(core::Rng& rng, double alpha) override;
  int triggers() const override { return triggers_; }

 private:
  PhResetOptions options_;
  PageHinkley test_;
  double epsilon_;
  double alpha_scale_ = 1.0;
  int triggers_ = 0;
};

}  // namespace volohm::learning
