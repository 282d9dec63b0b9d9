// FrozenLake tile maps: rows of S (start), F (frozen), H (hole), G (goal), as
// in Gymnasium.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/grid.h"

namespace volohm::core {

enum class Tile : char {
  kStart = 'S',
  kFrozen = 'F',
  kHole = 'H',
  kGoal = 'G'
};

using TileMap = Grid<Tile>;

// Parses rows of S/F/H/G separated by newlines (blank lines and surrounding
// spaces ignored). Requires a rectangle with at least one S and one G. `source`
// names the input in errors
// ("map.txt", "--map"): the message gives the line and what was expected.
TileMap ParseFrozenLakeMap(std::string_view text, std::string_view source);

// Reads and parses a FrozenLake map file.
TileMap LoadFrozenLakeMap(const std::string& path);

// Gymnasium's named maps "4x4" and "8x8"; throws InputError for any other name.
TileMap NamedFrozenLakeMap(std::string_view name);

// The map as rows of characters, one line per row.
std::string FormatFrozenLakeMap(const TileMap& map);

// Linear indices of the tiles equal to `tile`, in increasing order.
std::vector<int> CellsWithTile(const TileMap& map, Tile tile);

// The number of moves of a shortest 4-connected route from any start to any
// goal that avoids holes; -1 when no goal is reachable.
int ShortestRouteLength(const TileMap& map);

}  // namespace volohm::core
