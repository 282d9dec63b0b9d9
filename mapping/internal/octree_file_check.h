// Checks an OctoMap .bt or .ot file before OctoMap reads it. OctoMap's
// readers recurse once per level of the node stream without bounding the
// depth, read on past a truncated stream, and accept any resolution, so a
// corrupt file can overflow the stack or build a tree no query can use
// (found by fuzz/octree_file). Internal to mapping/.
#pragma once

#include <istream>
#include <string>

namespace volohm::mapping::internal {

struct OctreeFileFacts {
  bool binary = false;  // .bt (else .ot)
  double resolution = 0;
  long long nodes = 0;  // the header's size, equal to the nodes in the data
};

// Reads `in` to the end of the node data and throws InputError naming `path`
// and the first problem unless: the header is OctoMap's (.bt "# Octomap
// OcTree binary file" or .ot "# Octomap OcTree file"), its id is OcTree, its
// res is finite and > 0, the data hold exactly `size` nodes, no node lies
// deeper than OctoMap's 16 levels, the data are complete and (.ot) every
// log-odds is finite; and unless the tree fits the memory cap.
OctreeFileFacts CheckOctreeFile(std::istream& in, const std::string& path);

}  // namespace volohm::mapping::internal
