#include "mapping/internal/octree_file_check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/check.h"
#include "core/memory_budget.h"
#include "mapping/world_model.h"

namespace volohm::mapping::internal {
namespace {

constexpr int kTreeDepth = 16;          // OcTree's levels below the root
constexpr double kBytesPerNode = 80.0;  // a node and its share of child arrays

// Bytes an .ot node of `tree_type` holds between its log-odds and its child
// bits: ColorOcTreeNode::writeData adds its colour (r, g, b).
constexpr int kMaxOtherBytes = 3;
int OtherBytesPerNode(const std::string& tree_type) {
  return tree_type == "ColorOcTree" ? 3 : 0;
}

// The header after OctoMap's first line: "id", "size", "res" and "data"
// lines, comments (#) and blank lines; the data start after "data".
OctreeFileFacts ReadHeader(std::istream& in, const std::string& path,
                           bool binary) {
  OctreeFileFacts facts;
  facts.binary = binary;
  std::string line, id;
  bool have_size = false, have_res = false;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (key == "data") {
      VOLOHM_THROW_UNLESS(
          std::find(std::begin(kOccupancyTreeTypes),
                    std::end(kOccupancyTreeTypes),
                    id) != std::end(kOccupancyTreeTypes),
          where << "the header's id is '" << id
                << "'; expected an occupancy octree: 'id OcTree', 'id "
                   "ColorOcTree' or 'id OcTreeStamped'");
      VOLOHM_THROW_UNLESS(have_size && have_res,
                          where << "the header lacks its "
                                << (have_size ? "res" : "size")
                                << " line before 'data'");
      facts.tree_type = id;
      facts.data_begin = in.tellg();
      return facts;
    }
    if (key == "id") {
      words >> id;
    } else if (key == "size") {
      VOLOHM_THROW_UNLESS(
          static_cast<bool>(words >> facts.nodes) && facts.nodes > 0,
          where << "'" << line << "': expected 'size N' with N > 0 nodes");
      have_size = true;
    } else if (key == "res") {
      VOLOHM_THROW_UNLESS(
          static_cast<bool>(words >> facts.resolution),
          where << "'" << line << "': expected 'res R' with R in metres");
      CheckOctreeResolution(facts.resolution, where + "the header's res");
      have_res = true;
    } else {
      VOLOHM_THROW_UNLESS(false, where << "'" << line.substr(0, 60)
                                       << "' is not an OctoMap header line; "
                                          "expected id, size, res or data");
    }
  }
  VOLOHM_THROW_UNLESS(false, path << ": the header ends before its 'data' "
                                     "line");
  return facts;
}

// Walks the node stream depth first. .bt: each inner node holds 2 bytes,
// 2 bits per child (01 and 10 a leaf, 11 a child with children of its own).
// .ot: each node holds a float log-odds, its type's other bytes
// (OtherBytesPerNode) and a byte with one bit per child.
void WalkNodes(std::istream& in, const std::string& path,
               const OctreeFileFacts& facts) {
  core::RequireMemory(
      static_cast<double>(facts.nodes) * kBytesPerNode,
      path + " (" + std::to_string(facts.nodes) + " octree nodes)");
  const int other_bytes = OtherBytesPerNode(facts.tree_type);
  long long nodes = 1;             // the root
  std::vector<int> pending = {0};  // depths of the nodes still to read
  while (!pending.empty()) {
    const int depth = pending.back();
    pending.pop_back();
    VOLOHM_THROW_UNLESS(nodes <= facts.nodes,
                        path << ": the data hold more than the header's "
                             << facts.nodes << " nodes");
    if (facts.binary) {
      VOLOHM_THROW_UNLESS(depth < kTreeDepth,
                          path << ": a node at depth " << depth
                               << " has children; an OcTree has " << kTreeDepth
                               << " levels");
      unsigned char bytes[2];
      VOLOHM_THROW_UNLESS(
          static_cast<bool>(in.read(reinterpret_cast<char*>(bytes), 2)),
          path << ": the node data end after " << nodes
               << " nodes; the header promises " << facts.nodes);
      for (int child = 0; child < 8; ++child) {
        const int bits = (bytes[child / 4] >> (2 * (child % 4))) & 3;
        if (bits == 0) continue;
        ++nodes;
        if (bits == 3) pending.push_back(depth + 1);
      }
    } else {
      float log_odds = 0;
      char other[kMaxOtherBytes];
      unsigned char children = 0;
      VOLOHM_THROW_UNLESS(
          in.read(reinterpret_cast<char*>(&log_odds), sizeof log_odds) &&
              in.read(other, other_bytes) &&
              in.read(reinterpret_cast<char*>(&children), 1),
          path << ": the node data end after " << nodes
               << " nodes; the header promises " << facts.nodes);
      VOLOHM_THROW_UNLESS(
          std::isfinite(log_odds),
          path << ": node " << nodes << " has a non-finite log-odds");
      VOLOHM_THROW_UNLESS(children == 0 || depth < kTreeDepth,
                          path << ": a node at depth " << depth
                               << " has children; an OcTree has " << kTreeDepth
                               << " levels");
      for (int child = 0; child < 8; ++child) {
        if (children >> child & 1) {
          ++nodes;
          pending.push_back(depth + 1);
        }
      }
    }
  }
  VOLOHM_THROW_UNLESS(nodes == facts.nodes,
                      path << ": the data hold " << nodes
                           << " nodes; the header says size " << facts.nodes);
}

}  // namespace

OctreeFileFacts CheckOctreeFile(std::istream& in, const std::string& path) {
  std::string first;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  const bool binary = first.rfind("# Octomap OcTree binary file", 0) == 0;
  VOLOHM_THROW_UNLESS(
      binary || first.rfind("# Octomap OcTree file", 0) == 0,
      path << ":1: '" << first.substr(0, 60)
           << "' is not an OctoMap header; expected '# Octomap OcTree binary "
              "file' (.bt) or '# Octomap OcTree file' (.ot)");
  const OctreeFileFacts facts = ReadHeader(in, path, binary);
  WalkNodes(in, path, facts);
  return facts;
}

std::string OcTreeNodeStream(std::istream& in, const OctreeFileFacts& facts) {
  const int other_bytes = OtherBytesPerNode(facts.tree_type);
  in.clear();
  in.seekg(facts.data_begin);
  std::string nodes;
  nodes.reserve(static_cast<size_t>(facts.nodes) * 5);
  char log_odds[4], other[kMaxOtherBytes], children = 0;
  // Pre-order: a node, then each child's subtree; `pending` counts the nodes
  // announced by child bits and not read yet.
  for (long long pending = 1; pending > 0; --pending) {
    in.read(log_odds, sizeof log_odds);
    in.read(other, other_bytes);
    in.read(&children, 1);
    VOLOHM_DEMAND(in.good());  // CheckOctreeFile read the same bytes
    nodes.append(log_odds, sizeof log_odds).push_back(children);
    const auto bits = static_cast<unsigned char>(children);
    for (int child = 0; child < 8; ++child) pending += bits >> child & 1;
  }
  return nodes;
}

}  // namespace volohm::mapping::internal
