#include "learning/frozen_lake.h"

#include <cmath>

#include "core/check.h"

namespace volohm::learning {

using core::Cell;
using core::Tile;

void FrozenLakeOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(success_rate) && success_rate >= 0 && success_rate <= 1,
      "frozen_lake.success_rate = "
          << success_rate << " is invalid; expected a value in [0, 1]");
  for (const double r : reward_schedule) {
    VOLOHM_THROW_UNLESS(
        std::isfinite(r),
        "frozen_lake.reward_schedule has the non-finite value " << r);
  }
  VOLOHM_THROW_UNLESS(max_episode_steps > 0,
                      "frozen_lake.max_episode_steps = "
                          << max_episode_steps << " is invalid; expected > 0");
}

int RegisteredStepCap(std::string_view map_name) {
  return map_name == "8x8" ? 200 : 100;
}

FrozenLake::FrozenLake(core::TileMap map, const FrozenLakeOptions& options)
    : map_(std::move(map)), options_(options) {
  options_.Validate();
  starts_ = core::CellsWithTile(map_, Tile::kStart);
  VOLOHM_THROW_UNLESS(!starts_.empty(), "the FrozenLake map has no start tile");
  BuildTransitions();
}

void FrozenLake::SetHoles(const std::vector<int>& cells) {
  core::TileMap map = map_;
  for (const int cell : cells) {
    VOLOHM_THROW_UNLESS(cell >= 0 && cell < map.size(),
                        "hole cell " << cell << " lies outside the "
                                     << map.rows() << "x" << map.cols()
                                     << " map");
    map[cell] = Tile::kHole;
  }
  std::vector<int> starts = core::CellsWithTile(map, Tile::kStart);
  VOLOHM_THROW_UNLESS(!starts.empty(),
                      "the holes would cover every start tile; an Om event "
                      "must leave the lake a start");
  map_ = std::move(map);
  starts_ = std::move(starts);
  BuildTransitions();
}

void FrozenLake::BuildTransitions() {
  const int num_states = map_.size();
  transitions_.clear();
  offsets_.assign(static_cast<size_t>(num_states) * kNumActions + 1, 0);
  const auto move = [&](int state, int action) {
    Cell c = map_.CellOf(state);
    switch (action) {
      case 0:
        c.col = std::max(c.col - 1, 0);
        break;
      case 1:
        c.row = std::min(c.row + 1, map_.rows() - 1);
        break;
      case 2:
        c.col = std::min(c.col + 1, map_.cols() - 1);
        break;
      default:
        c.row = std::max(c.row - 1, 0);
        break;
    }
    return map_.Index(c);
  };
  const auto entry = [&](double probability, int next) {
    const Tile tile = map_[next];
    const int reward_index = tile == Tile::kGoal   ? 0
                             : tile == Tile::kHole ? 1
                                                   : 2;
    return Transition{probability, next, options_.reward_schedule[reward_index],
                      tile == Tile::kGoal || tile == Tile::kHole};
  };
  const double fail = (1.0 - options_.success_rate) / 2.0;
  for (int s = 0; s < num_states; ++s) {
    for (int a = 0; a < kNumActions; ++a) {
      offsets_[s * kNumActions + a] = static_cast<int>(transitions_.size());
      if (IsTerminalState(s)) {
        transitions_.push_back({1.0, s, 0.0, true});
      } else if (!options_.slippery) {
        transitions_.push_back(entry(1.0, move(s, a)));
      } else {
        transitions_.push_back(entry(fail, move(s, (a + 3) % 4)));
        transitions_.push_back(entry(options_.success_rate, move(s, a)));
        transitions_.push_back(entry(fail, move(s, (a + 1) % 4)));
      }
    }
  }
  offsets_.back() = static_cast<int>(transitions_.size());
}

int FrozenLake::Reset(core::Rng& rng) {
  steps_ = 0;
  state_ = starts_.size() == 1
               ? starts_.front()
               : starts_[rng.UniformInt(static_cast<uint32_t>(starts_.size()))];
  return state_;
}

const FrozenLake::Transition* FrozenLake::Sample(const Transition* begin,
                                                 const Transition* end,
                                                 core::Rng& rng) {
  if (end - begin == 1) return begin;  // absorbing entries
  return Choose(begin, end, rng.Uniform01());
}

const FrozenLake::Transition* FrozenLake::Choose(const Transition* begin,
                                                 const Transition* end,
                                                 double u) {
  // The first entry whose cumulative probability exceeds u (numpy's argmax
  // of an all-false mask is the first entry).
  double cumulative = 0;
  for (const Transition* t = begin; t != end; ++t) {
    cumulative += t->probability;
    if (cumulative > u) return t;
  }
  return begin;
}

const FrozenLake::Transition& FrozenLake::StepWithDraw(int action, double u) {
  VOLOHM_THROW_UNLESS(action >= 0 && action < kNumActions,
                      "action " << action
                                << " is out of range; expected 0 (left), 1 "
                                   "(down), 2 (right) or 3 (up)");
  const Transition* chosen = Choose(TransitionsBegin(state_, action),
                                    TransitionsEnd(state_, action), u);
  state_ = chosen->next_state;
  ++steps_;
  return *chosen;
}

int FrozenLake::ResetWithDraw(double u) {
  steps_ = 0;
  // Gymnasium's initial distribution: 1/k on each of the k start tiles, in
  // row-major order, summed as numpy's cumsum does; when rounding leaves the
  // sum below u, numpy's argmax picks cell 0, and so does this.
  const double share = 1.0 / static_cast<double>(starts_.size());
  double cumulative = 0;
  state_ = 0;
  for (const int start : starts_) {
    cumulative += share;
    if (cumulative > u) {
      state_ = start;
      break;
    }
  }
  return state_;
}

}  // namespace volohm::learning
