// Value-Difference Based Exploration (Tokic 2010): a per-state epsilon that
// follows the size of the learner's TD errors. With x = |alpha * delta| /
// sigma, f = (1 - e^-x) / (1 + e^-x) and eps(s) <- f / |A| + (1 - 1/|A|) *
// eps(s).
#pragma once

#include <vector>

#include "learning/exploration_rule.h"

namespace volohm::learning {

struct VdbeOptions {
  double sigma = 1.0;            // inverse sensitivity, > 0
  double initial_epsilon = 1.0;  // eps(s) before any update, in [0, 1]
  void Validate() const;
};

class VdbeRule final : public ExplorationRule {
 public:
  VdbeRule(int num_states, int num_actions, const VdbeOptions& options);

  std::string name() const override { return "vdbe"; }
  std::unique_ptr<ExplorationRule> Clone() const override {
    return std::make_unique<VdbeRule>(*this);
  }
  // The mean of the per-state epsilons (for traces).
  double epsilon() const override;
  bool per_step() const override { return true; }
  double StepEpsilon(int state) const override { return epsilon_[state]; }
  void AfterUpdate(int state, double scaled_td_error) override;

 private:
  VdbeOptions options_;
  double inverse_actions_;
  std::vector<double> epsilon_;
};

}  // namespace volohm::learning
