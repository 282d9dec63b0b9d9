#include "mapping/movingai.h"

#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/text_file.h"

namespace volohm::mapping {
namespace {

// Splits `text` into lines without their line ends ("\r\n" or "\n").
std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    pos = end + 1;
  }
  return lines;
}

bool IsMapChar(char c) {
  return c == '.' || c == 'G' || c == '@' || c == 'O' || c == 'T' || c == 'S' ||
         c == 'W';
}

// Reads "<key> <integer>" from a header line.
int HeaderNumber(std::string_view line, const char* key,
                 const std::string& source, int line_number) {
  std::istringstream in{std::string(line)};
  std::string word;
  long value = 0;
  std::string rest;
  const bool ok = (in >> word >> value) && word == key && !(in >> rest) &&
                  value > 0 && value <= 100000;
  VOLOHM_THROW_UNLESS(ok, source << ":" << line_number << ": '" << line
                                 << "' is not a valid header; expected '" << key
                                 << " N' with 0 < N <= 100000");
  return static_cast<int>(value);
}

}  // namespace

bool MovingAiMap::Passable(int x, int y, const MovingAiOptions& options) const {
  if (!cells.Contains({y, x})) return false;
  switch (cells.at({y, x})) {
    case '.':
    case 'G':
      return true;
    case 'S':
      return options.swamp_passable;
    case 'W':
      return options.water_passable;
    default:
      return false;
  }
}

core::Grid<uint8_t> MovingAiMap::Blocked(const MovingAiOptions& options) const {
  core::Grid<uint8_t> blocked(height(), width(), 0);
  for (int y = 0; y < height(); ++y) {
    for (int x = 0; x < width(); ++x)
      blocked.at({y, x}) = !Passable(x, y, options);
  }
  return blocked;
}

std::string FormatMovingAiMap(const MovingAiMap& map) {
  std::string out = "type " +
                    (map.type.empty() ? std::string("octile") : map.type) +
                    "\nheight " + std::to_string(map.height()) + "\nwidth " +
                    std::to_string(map.width()) + "\nmap\n";
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) out += map.cells.at({y, x});
    out += '\n';
  }
  return out;
}

MovingAiMap ParseMovingAiMap(std::string_view text, const std::string& source) {
  const auto lines = Lines(text);
  VOLOHM_THROW_UNLESS(lines.size() >= 4,
                      source << ": the file has " << lines.size()
                             << " lines; expected the 4 header lines 'type', "
                                "'height', 'width', 'map' and the rows");
  MovingAiMap map;
  {
    std::istringstream in{std::string(lines[0])};
    std::string word;
    const bool ok = (in >> word >> map.type) && word == "type";
    VOLOHM_THROW_UNLESS(
        ok, source << ":1: '" << lines[0]
                   << "' is not a valid header; expected 'type octile'");
  }
  const int height = HeaderNumber(lines[1], "height", source, 2);
  const int width = HeaderNumber(lines[2], "width", source, 3);
  VOLOHM_THROW_UNLESS(lines[3] == "map", source
                                             << ":4: '" << lines[3]
                                             << "'; expected the line 'map'");
  // The rows must be there before the grid is allocated: a header may claim
  // any size.
  VOLOHM_THROW_UNLESS(lines.size() - 4 >= static_cast<size_t>(height),
                      source << ": the map has " << lines.size() - 4
                             << " rows; the header declares height " << height);
  map.cells = core::Grid<char>(height, width, '@');
  int rows = 0;
  for (size_t i = 4; i < lines.size(); ++i) {
    const std::string_view row = lines[i];
    const int line_number = static_cast<int>(i) + 1;
    // Like Moving AI's own reader, take exactly `height` rows; anything after
    // them (some published copies append a citation) is not map data.
    if (rows == height) break;
    VOLOHM_THROW_UNLESS(static_cast<int>(row.size()) == width,
                        source << ":" << line_number << ": row has "
                               << row.size() << " cells; expected width "
                               << width);
    for (int x = 0; x < width; ++x) {
      VOLOHM_THROW_UNLESS(IsMapChar(row[x]),
                          source << ":" << line_number
                                 << ": unknown map character '" << row[x]
                                 << "' at column " << x + 1
                                 << "; expected one of . G @ O T S W");
      map.cells.at({rows, x}) = row[x];
    }
    ++rows;
  }
  VOLOHM_THROW_UNLESS(rows == height,
                      source << ": the map has " << rows
                             << " rows; the header declares height " << height);
  return map;
}

MovingAiMap LoadMovingAiMap(const std::string& path) {
  return ParseMovingAiMap(core::ReadTextFile(path, "Moving AI map"), path);
}

std::vector<ScenarioProblem> ParseMovingAiScenario(std::string_view text,
                                                   const std::string& source) {
  const auto lines = Lines(text);
  VOLOHM_THROW_UNLESS(!lines.empty(),
                      source << ": the scenario file is empty; expected "
                                "'version 1' and problem lines");
  {
    std::istringstream in{std::string(lines[0])};
    std::string word, version, rest;
    const bool ok = (in >> word >> version) && word == "version" &&
                    (version == "1" || version == "1.0") && !(in >> rest);
    VOLOHM_THROW_UNLESS(ok, source
                                << ":1: '" << lines[0]
                                << "'; expected 'version 1' or 'version 1.0'");
  }
  std::vector<ScenarioProblem> problems;
  for (size_t i = 1; i < lines.size(); ++i) {
    const int line_number = static_cast<int>(i) + 1;
    if (lines[i].find_first_not_of(" \t") == std::string_view::npos) continue;
    std::istringstream in{std::string(lines[i])};
    ScenarioProblem p;
    std::string rest;
    const bool ok =
        (in >> p.bucket >> p.map >> p.map_width >> p.map_height >> p.start_x >>
         p.start_y >> p.goal_x >> p.goal_y >> p.optimal_length) &&
        !(in >> rest) && std::isfinite(p.optimal_length) &&
        p.optimal_length >= 0 && p.map_width > 0 && p.map_height > 0;
    VOLOHM_THROW_UNLESS(
        ok, source << ":" << line_number << ": '" << lines[i]
                   << "' is not a problem line; expected 9 fields: bucket, "
                      "map, width, height, start x, start y, goal x, "
                      "goal y, optimal length >= 0");
    p.line = line_number;
    problems.push_back(p);
  }
  return problems;
}

std::vector<ScenarioProblem> LoadMovingAiScenario(const std::string& path) {
  return ParseMovingAiScenario(core::ReadTextFile(path, "Moving AI scenario"),
                               path);
}

void CheckScenarioAgainstMap(const std::vector<ScenarioProblem>& problems,
                             const MovingAiMap& map, const std::string& source,
                             const MovingAiOptions& options) {
  for (const auto& p : problems) {
    VOLOHM_THROW_UNLESS(
        p.map_width == map.width() && p.map_height == map.height(),
        source << ":" << p.line << ": the problem is for a " << p.map_width
               << "x" << p.map_height << " map; the map is " << map.width()
               << "x" << map.height());
    VOLOHM_THROW_UNLESS(map.Passable(p.start_x, p.start_y, options),
                        source << ":" << p.line << ": start (" << p.start_x
                               << ", " << p.start_y
                               << ") is outside the map or blocked");
    VOLOHM_THROW_UNLESS(map.Passable(p.goal_x, p.goal_y, options),
                        source << ":" << p.line << ": goal (" << p.goal_x
                               << ", " << p.goal_y
                               << ") is outside the map or blocked");
  }
}

}  // namespace volohm::mapping
