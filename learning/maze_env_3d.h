// A deterministic maze in three dimensions, for flight: the cells of a
// core::Grid3, 26 moves (or the 6 face moves), and a move that would leave the
// grid, enter a wall or cut a wall's edge or corner (core::MoveIsClear)
// leaves the agent where it is. The goal gives reward 1 and ends the episode,
// so a discounted learner learns the routes of fewest moves. The walls can
// change mid-run (SetWalls), as in MazeEnv.
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid3.h"
#include "learning/environment.h"

namespace volohm::learning {

class MazeEnv3d final : public Environment {
 public:
  // `walls`: non-zero = wall. Throws InputError when start or goal is not a
  // free cell.
  MazeEnv3d(const core::Grid3<uint8_t>& walls, core::Cell3 start,
            core::Cell3 goal, bool diagonal_moves = true);

  int Reset(core::Rng& rng) override;
  StepResult Step(int action, core::Rng& rng) override;
  int NumActions() const override { return static_cast<int>(moves_.size()); }
  int NumStates() const override { return walls_.size(); }

  // New walls, same size; the agent stays where it is.
  void SetWalls(const core::Grid3<uint8_t>& walls);
  int StateOf(core::Cell3 cell) const { return walls_.Index(cell); }
  core::Cell3 CellOf(int state) const { return walls_.CellOf(state); }
  // Action a is the move core::Moves3(diagonal_moves)[a].
  const core::Move3& MoveOf(int action) const { return moves_[action]; }

 private:
  bool Free(core::Cell3 c) const {
    return walls_.Contains(c) && walls_.at(c) == 0;
  }

  core::Grid3<uint8_t> walls_;
  core::Cell3 start_, goal_, cell_;
  const std::vector<core::Move3>& moves_;
};

}  // namespace volohm::learning
