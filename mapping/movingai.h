// Moving AI grid benchmarks (Sturtevant 2012): `.map` files and `.scen`
// scenario files. (0, 0) is the top-left cell; x is the column and y the row.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/grid.h"

namespace volohm::mapping {

struct MovingAiOptions {
  bool swamp_passable = true;   // 'S'
  bool water_passable = false;  // 'W'
};

struct MovingAiMap {
  std::string type;        // "octile" in every benchmark map
  core::Grid<char> cells;  // the characters, row y = line y of the map block

  int width() const { return cells.cols(); }
  int height() const { return cells.rows(); }
  // '.' and 'G' pass; '@', 'O' and 'T' block; 'S' and 'W' as the options say.
  bool Passable(int x, int y, const MovingAiOptions& options = {}) const;
  // true where blocked, row-major like `cells`.
  core::Grid<uint8_t> Blocked(const MovingAiOptions& options = {}) const;
};

// The file text of `map` ("type octile", height, width, "map", the rows).
std::string FormatMovingAiMap(const MovingAiMap& map);

// Parses the header (type, height, width, map) and the rows. `source` names the
// input in errors, which give the line and what was expected.
MovingAiMap ParseMovingAiMap(std::string_view text, const std::string& source);
MovingAiMap LoadMovingAiMap(const std::string& path);

struct ScenarioProblem {
  int bucket = 0;
  std::string map;  // the map's file name as written in the scenario
  int map_width = 0;
  int map_height = 0;
  int start_x = 0;
  int start_y = 0;
  int goal_x = 0;
  int goal_y = 0;
  double optimal_length = 0;  // octile, diagonal sqrt(2), no corner cutting
  int line = 0;               // line number in the file, for messages
};

// `version 1` or `version 1.0`, then one problem per line (tabs or spaces; 8 or
// fewer decimals). Blank lines are skipped.
std::vector<ScenarioProblem> ParseMovingAiScenario(std::string_view text,
                                                   const std::string& source);
std::vector<ScenarioProblem> LoadMovingAiScenario(const std::string& path);

// Throws InputError, naming the scenario line, when a problem's map size
// differs from `map`'s or its start or goal is outside the map or blocked.
void CheckScenarioAgainstMap(const std::vector<ScenarioProblem>& problems,
                             const MovingAiMap& map, const std::string& source,
                             const MovingAiOptions& options = {});

}  // namespace volohm::mapping
