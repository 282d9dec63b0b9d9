#include "learning/vec_frozen_lake.h"

#include "core/check.h"

namespace volohm::learning {

VecFrozenLake::VecFrozenLake(int n, const core::TileMap& map,
                             const FrozenLakeOptions& options)
    : max_episode_steps_(options.max_episode_steps) {
  VOLOHM_THROW_UNLESS(n >= 1, "num_envs = " << n << ", expected >= 1");
  lakes_.assign(n, FrozenLake(map, options));
  rngs_.assign(n, core::Rng(0));
  ended_.assign(n, 0);
}

void VecFrozenLake::Seed(const std::vector<uint64_t>& seeds) {
  VOLOHM_THROW_UNLESS(seeds.size() == lakes_.size(),
                      "seed: got " << seeds.size() << " seeds for "
                                   << lakes_.size() << " environments");
  for (size_t i = 0; i < seeds.size(); ++i) rngs_[i] = core::Rng(seeds[i]);
}

void VecFrozenLake::Reset(int64_t* observations) {
  for (int i = 0; i < size(); ++i) {
    observations[i] = lakes_[i].ResetWithDraw(rngs_[i].Uniform01());
    ended_[i] = 0;
  }
}

void VecFrozenLake::Step(const int64_t* actions, int64_t* observations,
                         double* rewards, bool* terminated, bool* truncated) {
  for (int i = 0; i < size(); ++i) {
    VOLOHM_THROW_UNLESS(
        actions[i] >= 0 && actions[i] < FrozenLake::kNumActions,
        "actions[" << i << "] = " << actions[i]
                   << " is out of range; expected 0 (left), 1 (down), 2 "
                      "(right) or 3 (up)");
  }
  for (int i = 0; i < size(); ++i) {
    FrozenLake& lake = lakes_[i];
    if (ended_[i]) {
      observations[i] = lake.ResetWithDraw(rngs_[i].Uniform01());
      rewards[i] = 0;
      terminated[i] = truncated[i] = false;
      ended_[i] = 0;
      continue;
    }
    const FrozenLake::Transition& t =
        lake.StepWithDraw(static_cast<int>(actions[i]), rngs_[i].Uniform01());
    observations[i] = t.next_state;
    rewards[i] = t.reward;
    terminated[i] = t.terminated;
    truncated[i] = lake.steps() >= max_episode_steps_;  // as TimeLimit does
    ended_[i] = terminated[i] || truncated[i];
  }
}

void VecFrozenLake::SetHoles(const std::vector<int>& cells) {
  for (FrozenLake& lake : lakes_) lake.SetHoles(cells);
}

}  // namespace volohm::learning
