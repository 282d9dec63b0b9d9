#include "learning/maze_env.h"

#include "core/check.h"

namespace volohm::learning {
namespace {

core::Grid<uint8_t> WallsOf(const std::vector<std::string>& rows) {
  VOLOHM_THROW_UNLESS(!rows.empty() && !rows[0].empty(), "the maze is empty");
  core::Grid<uint8_t> walls(static_cast<int>(rows.size()),
                            static_cast<int>(rows[0].size()), 0);
  for (int r = 0; r < walls.rows(); ++r) {
    VOLOHM_THROW_UNLESS(static_cast<int>(rows[r].size()) == walls.cols(),
                        "maze row " << r << " has " << rows[r].size()
                                    << " cells; expected " << walls.cols());
    for (int c = 0; c < walls.cols(); ++c) {
      VOLOHM_THROW_UNLESS(rows[r][c] == '.' || rows[r][c] == '#',
                          "maze cell [" << r << ", " << c << "] is '"
                                        << rows[r][c]
                                        << "'; expected '.' or '#'");
      walls.at({r, c}) = rows[r][c] == '#';
    }
  }
  return walls;
}

}  // namespace

MazeEnv::MazeEnv(const std::vector<std::string>& rows, core::Cell start,
                 core::Cell goal)
    : walls_(WallsOf(rows)), start_(start), goal_(goal), cell_(start) {
  VOLOHM_THROW_UNLESS(walls_.Contains(start) && !walls_.at(start),
                      "the maze's start " << start << " is not a free cell");
  VOLOHM_THROW_UNLESS(walls_.Contains(goal) && !walls_.at(goal),
                      "the maze's goal " << goal << " is not a free cell");
}

int MazeEnv::Reset(core::Rng& /*rng*/) {
  cell_ = start_;
  return StateOf(cell_);
}

StepResult MazeEnv::Step(int action, core::Rng& /*rng*/) {
  // FrozenLake's order: left, down, right, up.
  static constexpr int kDr[4] = {0, 1, 0, -1};
  static constexpr int kDc[4] = {-1, 0, 1, 0};
  VOLOHM_DEMAND(action >= 0 && action < 4);
  const core::Cell next{cell_.row + kDr[action], cell_.col + kDc[action]};
  if (walls_.Contains(next) && !walls_.at(next)) cell_ = next;
  StepResult result;
  result.state = StateOf(cell_);
  result.terminated = cell_ == goal_;
  result.reward = result.terminated ? 1.0 : 0.0;
  return result;
}

void MazeEnv::SetWalls(const std::vector<std::string>& rows) {
  core::Grid<uint8_t> walls = WallsOf(rows);
  VOLOHM_THROW_UNLESS(
      walls.rows() == walls_.rows() && walls.cols() == walls_.cols(),
      "the new walls are " << walls.rows() << " x " << walls.cols()
                           << "; expected " << walls_.rows() << " x "
                           << walls_.cols());
  walls_ = std::move(walls);
}

}  // namespace volohm::learning
