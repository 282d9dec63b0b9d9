// n FrozenLakes stepped together, for batched learners (the Python module's
// VecFrozenLake): each lake has its own random stream and draws as Gymnasium
// does (one uniform per reset and step, FrozenLake::StepWithDraw), truncates
// as Gymnasium's TimeLimit does, and resets as Gymnasium's vector autoreset
// mode NEXT_STEP does: the step after a lake's episode ends resets it (its
// action ignored, its reward 0, neither flag set) and returns the first
// observation.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rng.h"
#include "learning/frozen_lake.h"

namespace volohm::learning {

class VecFrozenLake {
 public:
  // Throws InputError for n < 1 or a step cap < 1.
  VecFrozenLake(int n, const core::TileMap& map,
                const FrozenLakeOptions& options);

  int size() const { return static_cast<int>(lakes_.size()); }
  // One stream per lake, from `seeds` (one each).
  void Seed(const std::vector<uint64_t>& seeds);
  // Resets every lake; writes the n first observations.
  void Reset(int64_t* observations);
  // One step of every lake, `actions[i]` in [0, 4) for lake i (checked
  // first: throws InputError naming the first bad one, stepping none).
  void Step(const int64_t* actions, int64_t* observations, double* rewards,
            bool* terminated, bool* truncated);
  // An Om event in every lake.
  void SetHoles(const std::vector<int>& cells);
  const FrozenLake& lake(int i) const { return lakes_.at(i); }

 private:
  int max_episode_steps_;
  std::vector<FrozenLake> lakes_;
  std::vector<core::Rng> rngs_;
  std::vector<uint8_t> ended_;
};

}  // namespace volohm::learning
