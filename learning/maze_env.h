// A deterministic grid maze (Sutton and Barto, section 8.3): four moves, a
// wall or the edge leaves the agent where it is, the goal gives reward 1 and
// ends the episode. The walls can change mid-run (SetWalls), as in the
// blocking and shortcut mazes.
#pragma once

#include <string>
#include <vector>

#include "core/grid.h"
#include "learning/environment.h"

namespace volohm::learning {

class MazeEnv final : public Environment {
 public:
  // `rows` of '.' (free) and '#' (wall), all of one length.
  MazeEnv(const std::vector<std::string>& rows, core::Cell start,
          core::Cell goal);

  int Reset(core::Rng& rng) override;
  StepResult Step(int action, core::Rng& rng) override;
  int NumActions() const override { return 4; }
  int NumStates() const override { return walls_.size(); }

  // New walls, same size; the agent stays where it is (a wall that lands
  // on it does not move it).
  void SetWalls(const std::vector<std::string>& rows);
  int StateOf(core::Cell cell) const { return walls_.Index(cell); }

 private:
  core::Grid<uint8_t> walls_;
  core::Cell start_, goal_, cell_;
};

}  // namespace volohm::learning
