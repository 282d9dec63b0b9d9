#include "learning/maze_env_3d.h"

#include "core/check.h"

namespace volohm::learning {

MazeEnv3d::MazeEnv3d(const core::Grid3<uint8_t>& walls, core::Cell3 start,
                     core::Cell3 goal, bool diagonal_moves)
    : walls_(walls),
      start_(start),
      goal_(goal),
      cell_(start),
      moves_(core::Moves3(diagonal_moves)) {
  VOLOHM_THROW_UNLESS(Free(start),
                      "the maze's start " << start << " is not a free cell");
  VOLOHM_THROW_UNLESS(Free(goal),
                      "the maze's goal " << goal << " is not a free cell");
}

int MazeEnv3d::Reset(core::Rng& /*rng*/) {
  cell_ = start_;
  return StateOf(cell_);
}

StepResult MazeEnv3d::Step(int action, core::Rng& /*rng*/) {
  VOLOHM_DEMAND(action >= 0 && action < NumActions());
  const core::Move3& m = moves_[action];
  if (core::MoveIsClear(cell_, m, [&](core::Cell3 c) { return Free(c); })) {
    cell_ = m.From(cell_);
  }
  StepResult result;
  result.state = StateOf(cell_);
  result.terminated = cell_ == goal_;
  result.reward = result.terminated ? 1.0 : 0.0;
  return result;
}

void MazeEnv3d::SetWalls(const core::Grid3<uint8_t>& walls) {
  VOLOHM_THROW_UNLESS(
      walls.layers() == walls_.layers() && walls.rows() == walls_.rows() &&
          walls.cols() == walls_.cols(),
      "the new walls are " << walls.layers() << " x " << walls.rows() << " x "
                           << walls.cols() << "; expected " << walls_.layers()
                           << " x " << walls_.rows() << " x " << walls_.cols());
  walls_ = walls;
}

}  // namespace volohm::learning
