// Gymnasium's FrozenLake-v1, transition for transition: actions 0 LEFT, 1 DOWN,
// 2 RIGHT, 3 UP; moves clip at the border; goal and hole tiles are absorbing
// with reward 0; slippery moves go to (a-1) mod 4, a, (a+1) mod 4 with (1-p)/2,
// p, (1-p)/2; the TimeLimit step cap truncates.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "core/frozen_lake_map.h"
#include "learning/environment.h"

namespace volohm::learning {

struct FrozenLakeOptions {
  bool slippery = false;
  double success_rate =
      1.0 / 3.0;  // probability of the intended move when slippery
  // Rewards for entering the goal, a hole, and any other tile (Gymnasium's
  // reward_schedule).
  std::array<double, 3> reward_schedule = {1.0, 0.0, 0.0};
  int max_episode_steps =
      100;  // the TimeLimit; Gymnasium registers 100 for 4x4, 200 for 8x8

  void Validate() const;
};

// Gymnasium's registered step cap for a named map: 200 for "8x8", else 100.
int RegisteredStepCap(std::string_view map_name);

class FrozenLake final : public Environment {
 public:
  static constexpr int kNumActions = 4;

  struct Transition {
    double probability;
    int next_state;
    double reward;
    bool terminated;
  };

  FrozenLake(core::TileMap map, const FrozenLakeOptions& options);

  int Reset(core::Rng& rng) override;
  // Inline: the replicate loop steps a FrozenLake millions of times a second.
  StepResult Step(int action, core::Rng& rng) override {
    // A deterministic table has exactly one entry per (state, action), at state
    // * 4 + action.
    const Transition* chosen =
        !options_.slippery ? &transitions_[state_ * kNumActions + action]
                           : Sample(TransitionsBegin(state_, action),
                                    TransitionsEnd(state_, action), rng);
    state_ = chosen->next_state;
    ++steps_;
    return {state_, chosen->reward, chosen->terminated,
            !chosen->terminated && steps_ >= options_.max_episode_steps};
  }
  int NumActions() const override { return kNumActions; }
  int NumStates() const override { return map_.size(); }

  // The entries of P[state][action], in Gymnasium's order.
  const Transition* TransitionsBegin(int state, int action) const {
    return &transitions_[offsets_[state * kNumActions + action]];
  }
  const Transition* TransitionsEnd(int state, int action) const {
    return &transitions_[offsets_[state * kNumActions + action + 1]];
  }

  // Gymnasium's own stepping, given the uniform draw in [0, 1) its np_random
  // makes for every step, slippery or not (the Python module draws it from
  // the environment's numpy generator, so its streams are Gymnasium's): the
  // transition taken. The step cap is not applied: Gymnasium's is a wrapper
  // (TimeLimit). Throws InputError for an action outside [0, 4).
  const Transition& StepWithDraw(int action, double u);
  // Gymnasium's reset: a start tile drawn with `u`, uniformly over them.
  int ResetWithDraw(double u);
  int state() const { return state_; }

  // Turns the given cells into holes and rebuilds the transitions (an Om
  // event).
  void SetHoles(const std::vector<int>& cells);

  bool IsTerminalState(int state) const {
    return map_[state] == core::Tile::kHole || map_[state] == core::Tile::kGoal;
  }
  const core::TileMap& map() const { return map_; }
  const FrozenLakeOptions& options() const { return options_; }
  const std::vector<int>& start_states() const { return starts_; }
  int steps() const { return steps_; }

 private:
  void BuildTransitions();
  static const Transition* Sample(const Transition* begin,
                                  const Transition* end, core::Rng& rng);
  // Gymnasium's categorical_sample with its draw `u`.
  static const Transition* Choose(const Transition* begin,
                                  const Transition* end, double u);

  core::TileMap map_;
  FrozenLakeOptions options_;
  std::vector<int> starts_;
  std::vector<Transition> transitions_;
  std::vector<int> offsets_;  // S * A + 1 offsets into transitions_
  int state_ = 0;
  int steps_ = 0;
};

}  // namespace volohm::learning
