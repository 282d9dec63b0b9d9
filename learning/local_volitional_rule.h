// `volitional-local`, beyond the paper: the volitional spike and decay, but
// only in the states near the change. An Om event that says where the world
// changed (OnOmEventAt) raises epsilon in those states alone; everywhere
// else the learner acts with the floor, so the routes it still knows are
// not disturbed. An Om event without a place (a performance drop, or
// OnOmEvent) spikes every state, as the volitional rule does.
#pragma once

#include <vector>

#include "learning/volitional_rule.h"

namespace volohm::learning {

class LocalVolitionalRule final : public ExplorationRule {
 public:
  LocalVolitionalRule(int num_states, const VolitionalOptions& options);

  std::string name() const override { return "volitional-local"; }
  std::unique_ptr<ExplorationRule> Clone() const override {
    return std::make_unique<LocalVolitionalRule>(*this);
  }
  // The epsilon near the change (the volitional rule's).
  double epsilon() const override { return inner_.epsilon(); }
  EpisodeSettings BeginEpisode(core::Rng& rng, double alpha) override {
    return inner_.BeginEpisode(rng, alpha);
  }
  void EndEpisode(const EpisodeOutcome& outcome) override {
    inner_.EndEpisode(outcome);
    if (inner_.triggers() > triggers_seen_) SpikeEverywhere();
  }
  void OnOmEvent() override;
  void OnOmEventAt(const std::vector<int>& states) override;
  void OnMastery() override { inner_.OnMastery(); }
  bool per_step() const override { return true; }
  double StepEpsilon(int state) const override {
    return near_[state] ? inner_.StepEpsilon(state) : floor_;
  }
  void AfterUpdate(int state, double scaled_td_error) override {
    inner_.AfterUpdate(state, scaled_td_error);
  }
  int triggers() const override { return inner_.triggers(); }

 private:
  void SpikeEverywhere();

  VolitionalRule inner_;
  double floor_;
  std::vector<bool> near_;  // by state: where the current spike applies
  int triggers_seen_ = 0;
};

}  // namespace volohm::learning
