// A tabular agent: a Q-learner, the exploration rule that sets its epsilon,
// and, for Dyna-Q and Dyna-Q+, a model replayed after each real step.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "learning/dyna_model.h"
#include "learning/exploration_rule.h"
#include "learning/q_learner.h"

namespace volohm::learning {

class Agent {
 public:
  Agent(std::string name, QLearner learner,
        std::unique_ptr<ExplorationRule> rule,
        std::optional<DynaOptions> dyna = std::nullopt);
  Agent(Agent&&) = default;
  Agent& operator=(Agent&&) = default;
  // A copy in the same state: values, rule, model and clocks.
  Agent(const Agent& other);

  // Call at the start of every episode: the rule draws or updates its episode
  // epsilon.
  void BeginEpisode(core::Rng& rng) {
    const EpisodeSettings settings =
        rule_->BeginEpisode(rng, learner_.options().alpha);
    episode_epsilon_ = settings.epsilon;
    alpha_ = settings.alpha;
  }

  // Epsilon-greedy: with probability epsilon a uniform action, else the greedy
  // one.
  int Act(int state, core::Rng& rng) {
    const double epsilon =
        per_step_ ? rule_->StepEpsilon(state) : episode_epsilon_;
    if (rng.Uniform01() < epsilon) {
      return static_cast<int>(
          rng.UniformInt(static_cast<uint32_t>(learner_.num_actions())));
    }
    return learner_.Greedy(state, rng);
  }

  void Learn(int state, int action, double reward, int next_state,
             bool terminated, core::Rng& rng) {
    const double td =
        learner_.Update(state, action, reward, next_state, terminated, alpha_);
    ++time_;
    if (per_step_) rule_->AfterUpdate(state, alpha_ * td);
    if (dyna_) {
      dyna_->Record(state, action, reward, next_state, terminated, time_);
      dyna_->Plan(learner_, alpha_, time_, rng);
    }
  }

  void EndEpisode(const EpisodeOutcome& outcome) { rule_->EndEpisode(outcome); }
  void OnOmEvent() { rule_->OnOmEvent(); }
  void OnOmEventAt(const std::vector<int>& states) {
    rule_->OnOmEventAt(states);
  }
  void OnMastery() { rule_->OnMastery(); }

  const std::string& name() const { return name_; }
  const QLearner& learner() const { return learner_; }
  QLearner& mutable_learner() { return learner_; }
  const ExplorationRule& rule() const { return *rule_; }
  // Epsilon as set at the start of the current episode (per-step rules: their
  // mean or current).
  double episode_epsilon() const { return episode_epsilon_; }
  double alpha() const { return alpha_; }

 private:
  std::string name_;
  QLearner learner_;
  std::unique_ptr<ExplorationRule> rule_;
  std::optional<DynaModel> dyna_;
  bool per_step_;
  double episode_epsilon_ = 0;
  double alpha_;
  long time_ = 0;
};

}  // namespace volohm::learning
