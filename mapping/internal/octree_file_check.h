// Checks an OctoMap .bt or .ot file before OctoMap reads it. OctoMap's
// readers recurse once per level of the node stream without bounding the
// depth, read on past a truncated stream, and accept any resolution, so a
// corrupt file can overflow the stack or build a tree no query can use
// (found by fuzz/octree_file). Internal to mapping/.
#pragma once

#include <istream>
#include <string>

namespace volohm::mapping::internal {

// The occupancy octree types whose files OctoMap writes in the OcTree's
// layout: the same .bt stream (occupancy bits), and in .ot the same log-odds
// per node, ColorOcTree's followed by its colour (3 bytes). OcTreeStamped
// does not write its time stamps.
inline constexpr const char* kOccupancyTreeTypes[] = {"OcTree", "ColorOcTree",
                                                      "OcTreeStamped"};

struct OctreeFileFacts {
  bool binary = false;    // .bt (else .ot)
  std::string tree_type;  // the header's id, one of kOccupancyTreeTypes
  double resolution = 0;
  long long nodes = 0;  // the header's size, equal to the nodes in the data
  std::streamoff data_begin = 0;  // the first byte after the "data" line
};

// Reads `in` to the end of the node data and throws InputError naming `path`
// and the first problem unless: the header is OctoMap's (.bt "# Octomap
// OcTree binary file" or .ot "# Octomap OcTree file"), its id is one of
// kOccupancyTreeTypes, its
// res is finite and > 0, the data hold exactly `size` nodes, no node lies
// deeper than OctoMap's 16 levels, the data are complete and (.ot) every
// log-odds is finite; and unless the tree fits the memory cap.
OctreeFileFacts CheckOctreeFile(std::istream& in, const std::string& path);

// The node stream of a checked .ot file (read from facts.data_begin) as an
// OcTree's: each node's log-odds and child bits, its other data dropped.
std::string OcTreeNodeStream(std::istream& in, const OctreeFileFacts& facts);

}  // namespace volohm::mapping::internal
