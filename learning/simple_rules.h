// The paper's two plain rules: a fixed epsilon, and an epsilon drawn anew each
// episode.
#pragma once

#include "learning/exploration_rule.h"

namespace volohm::learning {

struct FixedEpsilonOptions {
  double epsilon = 0.1;
  void Validate() const;
};

class FixedEpsilonRule final : public ExplorationRule {
 public:
  explicit FixedEpsilonRule(const FixedEpsilonOptions& options);
  std::string name() const override { return "fixed"; }
  std::unique_ptr<ExplorationRule> Clone() const override {
    return std::make_unique<FixedEpsilonRule>(*this);
  }
  double epsilon() const override { return options_.epsilon; }

 private:
  FixedEpsilonOptions options_;
};

struct RandomEpsilonOptions {
  double low =
      0.01;  // epsilon ~ U(low, high), drawn at the start of each episode
  double high = 0.5;
  void Validate() const;
};

class RandomEpsilonRule final : public ExplorationRule {
 public:
  explicit RandomEpsilonRule(const RandomEpsilonOptions& options);
  std::string name() const override { return "random"; }
  std::unique_ptr<ExplorationRule> Clone() const override {
    return std::make_unique<RandomEpsilonRule>(*this);
  }
  double epsilon() const override { return epsilon_; }
  EpisodeSettings BeginEpisode(core::Rng& rng, double alpha) override {
    epsilon_ = rng.Uniform(options_.low, options_.high);
    return {epsilon_, alpha};
  }

 private:
  RandomEpsilonOptions options_;
  double epsilon_;
};

}  // namespace volohm::learning
