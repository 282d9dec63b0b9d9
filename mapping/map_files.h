// Any map the project reads, seen from above: FrozenLake maps (named or files),
// Moving AI
// `.map` files and OctoMap `.bt`/`.ot` files. Backs `volohm map
// info|render|convert`.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/grid.h"
#include "core/image.h"
#include "mapping/change_detector.h"
#include "mapping/ground_truth_world.h"
#include "mapping/height_band.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

enum class MapFormat { kFrozenLake, kMovingAi, kOctree, kMapServer };
const char* MapFormatName(MapFormat format);

// Octrees and map_server maps keep row 0 at the lowest y, and are drawn
// north up; the grids' row 0 is their first line, drawn at the top.
inline bool RowZeroIsSouth(MapFormat format) {
  return format == MapFormat::kOctree || format == MapFormat::kMapServer;
}

// By name and extension: "4x4"/"8x8" and other text files are FrozenLake,
// `.map` is Moving AI, `.bt`/`.ot` are octrees, `.yaml` a ROS map_server map
// (mapping/map_server.h).
MapFormat DetectMapFormat(const std::string& path);

struct SliceOptions {
  // The height band an octree is projected from, metres.
  double z_min = kDefaultBandZMin;
  double z_max = kDefaultBandZMax;
  void Validate() const;
};

// One state per grid cell, or per octree column (at the octree's resolution).
struct TopDownMap {
  MapFormat format = MapFormat::kFrozenLake;
  core::Grid<CellState> cells;
  double cell_size = 1.0;  // metres per cell
  Eigen::Vector2d origin =
      Eigen::Vector2d::Zero();  // world x, y of cell (0, 0)'s corner
};

// Grids: blocked cells (FrozenLake holes, Moving AI obstacles) are blocked, the
// rest free.
TopDownMap LoadTopDown(const std::string& path, const SliceOptions& slice = {});

// A grid map's blocked cells (FrozenLake holes, Moving AI obstacles), row 0
// first.
core::Grid<uint8_t> LoadBlockedGrid(const std::string& path);

// The projection of an octree already loaded, over its own bounds at its
// resolution.
TopDownMap OctreeTopDown(const WorldModel& model, const SliceOptions& slice);

// How an octree is looked at: from above (the height band's projection), or
// from the side through a slab, z up: seen along +y (x to the right) or along
// -x (y to the right).
enum class OctreeView { kTop, kSide, kFront };
// "top", "side", "front"; ParseOctreeView throws InputError naming the value.
const char* OctreeViewName(OctreeView view);
OctreeView ParseOctreeView(const std::string& name);

// The side (or front) view of the slab [slab_min, slab_max] metres of y (or
// x) of an octree, over its known bounds at its resolution, as a TopDownMap
// whose second axis is z: a line of sight through the slab with an occupied
// voxel is blocked, one with free voxels only is free, one with none unknown
// (the top view's rule, turned on its side).
TopDownMap OctreeSideView(const WorldModel& model, OctreeView view,
                          double slab_min, double slab_max);

// Columns of the octree's resolution over its known bounds, with the band of
// `slice`: the frame of its top-down projection.
CellFrame OctreeColumnFrame(const WorldModel& model, const SliceOptions& slice);

struct MapInfo {
  MapFormat format = MapFormat::kFrozenLake;
  int width = 0;  // cells or columns
  int height = 0;
  double resolution = 1.0;  // metres per cell or voxel
  long occupied = 0;        // top-down cells by state
  long free = 0;
  long unknown = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // metres
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::string octree_type;  // octrees only: the file's id, e.g. ColorOcTree
  size_t octree_nodes = 0;
  size_t octree_leaves = 0;
  size_t octree_occupied_leaves = 0;
};

MapInfo DescribeMap(const std::string& path, const SliceOptions& slice = {});
std::string FormatMapInfo(const std::string& path, const MapInfo& info);

// A picture of the top-down map: blocked black, free white, unknown grey; at
// most `max_side` pixels on the longer side, at least one pixel per cell when
// it fits. Octree projections are drawn north up.
struct TopDownPicture {
  core::Image image;
  TopDownMap map;
  double scale = 1;  // pixels per cell
  // The pixel of world point `xy` (metres), for drawing on the picture.
  Eigen::Vector2d PixelOf(const Eigen::Vector2d& xy) const;
};
TopDownPicture DrawTopDown(const TopDownMap& map, int max_side = 1024);

// The same, written as a PNG.
void RenderTopDown(const TopDownMap& map, const std::string& png_path,
                   int max_side = 1024);

// Throws InputError, naming the grid and the resolution, unless a grid of
// `rows` x `cols` cells under `world`, its cell (0, 0) at `origin`, fits the
// octree's key range at `resolution` and its voxels fit the memory cap
// (core/memory_budget.h).
void RequireGridFitsOctree(int rows, int cols, const GridWorldOptions& world,
                           double resolution,
                           const Eigen::Vector2d& origin = {0, 0});

// The ground-truth octree of a grid: obstacles of `world.obstacle_height`
// from `world.floor_z`, and the free cells known free up to that height, at
// voxel size `resolution`.
WorldModel GridToOctree(const core::Grid<uint8_t>& blocked,
                        const GridWorldOptions& world, double resolution);

// The ground truth of the ROS map_server map at `path` as a navigation world
// (navigation/scenario.h) drives through it: an octree at the map's
// resolution, where the map lies, its free pixels free and every other pixel
// an obstacle of `world.obstacle_height` from `world.floor_z`: space no one
// has seen is not driven through.
WorldModel MapServerWorldOctree(const std::string& path,
                                const GridWorldOptions& world);

// A grid (FrozenLake or Moving AI) into a `.bt`/`.ot` ground-truth octree
// (obstacles of `world.obstacle_height`, free space known up to that height;
// resolution `resolution`), or an octree into a Moving AI `.map` slice (blocked
// '@', unknown 'O', free '.').
void ConvertMap(const std::string& in, const std::string& out,
                const SliceOptions& slice, const GridWorldOptions& world,
                double resolution);

}  // namespace volohm::mapping
