#include "core/frozen_lake_map.h"

#include <deque>

#include "core/text_file.h"

namespace volohm::core {
namespace {

bool IsTileChar(char c) { return c == 'S' || c == 'F' || c == 'H' || c == 'G'; }

std::string_view Trim(std::string_view s) {
  const auto not_space = [](char c) {
    return c != ' ' && c != '\t' && c != '\r';
  };
  while (!s.empty() && !not_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && !not_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

TileMap ParseFrozenLakeMap(std::string_view text, std::string_view source) {
  std::vector<std::string> rows;
  std::vector<int> line_numbers;
  int line_number = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    ++line_number;
    const std::string_view line = Trim(text.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty()) continue;
    for (size_t col = 0; col < line.size(); ++col) {
      VOLOHM_THROW_UNLESS(IsTileChar(line[col]),
                          source << ":" << line_number
                                 << ": unknown map character '" << line[col]
                                 << "' at column " << col + 1
                                 << "; expected one of S, F, H, G");
    }
    if (!rows.empty()) {
      VOLOHM_THROW_UNLESS(
          line.size() == rows.front().size(),
          source << ":" << line_number << ": row has " << line.size()
                 << " tiles but the first row has " << rows.front().size()
                 << "; expected a rectangular map");
    }
    rows.emplace_back(line);
    line_numbers.push_back(line_number);
  }
  VOLOHM_THROW_UNLESS(
      !rows.empty(),
      source << ": the map is empty; expected rows of S, F, H, G");
  TileMap map(static_cast<int>(rows.size()),
              static_cast<int>(rows.front().size()), Tile::kFrozen);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c)
      map.at({r, c}) = static_cast<Tile>(rows[r][c]);
  }
  VOLOHM_THROW_UNLESS(
      !CellsWithTile(map, Tile::kStart).empty(),
      source << ": the map has no start tile; expected at least one 'S'");
  VOLOHM_THROW_UNLESS(
      !CellsWithTile(map, Tile::kGoal).empty(),
      source << ": the map has no goal tile; expected at least one 'G'");
  return map;
}

TileMap LoadFrozenLakeMap(const std::string& path) {
  return ParseFrozenLakeMap(
      ReadTextFile(path, "map file (rows of S/F/H/G, or the name 4x4 or 8x8)"),
      path);
}

TileMap NamedFrozenLakeMap(std::string_view name) {
  if (name == "4x4") {
    return ParseFrozenLakeMap("SFFF\nFHFH\nFFFH\nHFFG\n", "4x4");
  }
  if (name == "8x8") {
    return ParseFrozenLakeMap(
        "SFFFFFFF\nFFFFFFFF\nFFFHFFFF\nFFFFFHFF\nFFFHFFFF\nFHHFFFHF\nFHFFHFHF\n"
        "FFFHFFFG\n",
        "8x8");
  }
  VOLOHM_THROW_UNLESS(
      false, "unknown named map '" << name << "'; expected 4x4 or 8x8");
}

std::string FormatFrozenLakeMap(const TileMap& map) {
  std::string out;
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c)
      out += static_cast<char>(map.at({r, c}));
    out += '\n';
  }
  return out;
}

std::vector<int> CellsWithTile(const TileMap& map, Tile tile) {
  std::vector<int> cells;
  for (int i = 0; i < map.size(); ++i) {
    if (map[i] == tile) cells.push_back(i);
  }
  return cells;
}

int ShortestRouteLength(const TileMap& map) {
  std::vector<int> distance(map.size(), -1);
  std::deque<int> frontier;
  for (const int s : CellsWithTile(map, Tile::kStart)) {
    distance[s] = 0;
    frontier.push_back(s);
  }
  constexpr int kDr[4] = {0, 1, 0, -1};
  constexpr int kDc[4] = {-1, 0, 1, 0};
  while (!frontier.empty()) {
    const int s = frontier.front();
    frontier.pop_front();
    if (map[s] == Tile::kGoal) return distance[s];
    if (map[s] == Tile::kHole) continue;
    const Cell c = map.CellOf(s);
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.row + kDr[k], c.col + kDc[k]};
      if (!map.Contains(n)) continue;
      const int ni = map.Index(n);
      if (distance[ni] >= 0 || map[ni] == Tile::kHole) continue;
      distance[ni] = distance[s] + 1;
      frontier.push_back(ni);
    }
  }
  return -1;
}

}  // namespace volohm::core
