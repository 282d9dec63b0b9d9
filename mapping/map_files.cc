#include "mapping/map_files.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/frozen_lake_map.h"
#include "core/memory_budget.h"
#include "core/png_file.h"
#include "core/text_table.h"
#include "mapping/grid_abstraction.h"
#include "mapping/map_server.h"
#include "mapping/movingai.h"
#include "mapping/world_model.h"

namespace volohm::mapping {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A map_server map as a top-down map in metres (its pixels the cells).
TopDownMap MapServerTopDown(const std::string& path) {
  MapServerMap server = LoadMapServerMap(path);
  TopDownMap map;
  map.format = MapFormat::kMapServer;
  map.cells = std::move(server.cells);
  map.cell_size = server.resolution;
  map.origin = server.origin;
  return map;
}

core::Grid<uint8_t> BlockedGridOf(const std::string& path, MapFormat format) {
  if (format == MapFormat::kMovingAi) return LoadMovingAiMap(path).Blocked();
  if (format == MapFormat::kMapServer) {
    // Unknown space is not free to plan through: blocked, as Moving AI's
    // out-of-bounds cells.
    const TopDownMap top = MapServerTopDown(path);
    core::Grid<uint8_t> blocked(top.cells.rows(), top.cells.cols(), 0);
    for (int i = 0; i < top.cells.size(); ++i) {
      blocked[i] = top.cells[i] != CellState::kFree;
    }
    return blocked;
  }
  const core::TileMap tiles = path == "4x4" || path == "8x8"
                                  ? core::NamedFrozenLakeMap(path)
                                  : core::LoadFrozenLakeMap(path);
  core::Grid<uint8_t> blocked(tiles.rows(), tiles.cols(), 0);
  for (int i = 0; i < tiles.size(); ++i)
    blocked[i] = tiles[i] == core::Tile::kHole ? 1 : 0;
  return blocked;
}

// A map_server map as an octree at its own resolution, where it lies: free
// pixels free and occupied ones obstacles up to world.obstacle_height, from
// world.floor_z; unknown pixels stay unknown, or with `unknown_blocked` are
// obstacles too.
WorldModel MapServerToOctree(const TopDownMap& top,
                             const GridWorldOptions& world,
                             bool unknown_blocked = false) {
  world.Validate();
  GridWorldOptions pixels = world;
  pixels.cell_size = top.cell_size;
  RequireGridFitsOctree(top.cells.rows(), top.cells.cols(), pixels,
                        top.cell_size, top.origin);
  WorldModelOptions options;
  options.resolution = top.cell_size;
  WorldModel model(options);
  std::vector<Box> boxes[2];  // free, blocked
  const Eigen::Vector3d shift(top.origin.x(), top.origin.y(), 0);
  for (int i = 0; i < top.cells.size(); ++i) {
    const CellState state = top.cells[i];
    if (state == CellState::kUnknown && !unknown_blocked) continue;
    Box box = CellBox(top.cells.CellOf(i), pixels);
    box.min += shift;
    box.max += shift;
    boxes[state != CellState::kFree].push_back(box);
  }
  model.FillBoxes(boxes[0], WorldModel::Fill::kFree);
  model.FillBoxes(boxes[1], WorldModel::Fill::kOccupied);
  return model;
}

}  // namespace

CellFrame OctreeColumnFrame(const WorldModel& model,
                            const SliceOptions& slice) {
  Eigen::Vector3d lo, hi;
  model.Bounds(lo, hi);
  const double res = model.resolution();
  CellFrame frame;
  frame.origin_x = std::floor(lo.x() / res) * res;
  frame.origin_y = std::floor(lo.y() / res) * res;
  frame.cell_size = res;
  frame.cols = std::max(
      1, static_cast<int>(std::ceil((hi.x() - frame.origin_x) / res - 1e-6)));
  frame.rows = std::max(
      1, static_cast<int>(std::ceil((hi.y() - frame.origin_y) / res - 1e-6)));
  frame.z_min = slice.z_min;
  frame.z_max = slice.z_max;
  return frame;
}

TopDownMap OctreeTopDown(const WorldModel& model, const SliceOptions& slice) {
  GridAbstractionOptions options;
  options.frame = OctreeColumnFrame(model, slice);
  const double res = model.resolution();
  const GridAbstraction abstraction(model, options);
  TopDownMap map;
  map.format = MapFormat::kOctree;
  map.cells = abstraction.projection();
  map.cell_size = res;
  map.origin = {options.frame.origin_x, options.frame.origin_y};
  return map;
}

const char* OctreeViewName(OctreeView view) {
  switch (view) {
    case OctreeView::kSide:
      return "side";
    case OctreeView::kFront:
      return "front";
    default:
      return "top";
  }
}

OctreeView ParseOctreeView(const std::string& name) {
  for (const OctreeView v :
       {OctreeView::kTop, OctreeView::kSide, OctreeView::kFront}) {
    if (name == OctreeViewName(v)) return v;
  }
  VOLOHM_THROW_UNLESS(false, "unknown view '" << name
                                              << "'; expected top, side or "
                                                 "front");
  return OctreeView::kTop;
}

TopDownMap OctreeSideView(const WorldModel& model, OctreeView view,
                          double slab_min, double slab_max) {
  VOLOHM_THROW_UNLESS(view != OctreeView::kTop,
                      "OctreeSideView takes the side or front view");
  VOLOHM_THROW_UNLESS(
      std::isfinite(slab_min) && std::isfinite(slab_max) && slab_min < slab_max,
      "slab [" << slab_min << ", " << slab_max
               << "] is invalid; expected finite metres with "
                  "min < max");
  const double res = model.resolution();
  Eigen::Vector3d lo, hi;
  model.Bounds(lo, hi);
  // The picture's axes: (x, z) seen from the side, (y, z) from the front.
  const int across = view == OctreeView::kSide ? 0 : 1;
  const int along = 1 - across;
  VOLOHM_THROW_UNLESS(
      slab_max > lo[along] && slab_min < hi[along],
      "slab [" << slab_min << ", " << slab_max << "] misses the octree's "
               << (along == 1 ? "y" : "x") << " range [" << lo[along] << ", "
               << hi[along] << "] m; expected a slab that meets it");
  slab_min = std::max(slab_min, lo[along]);
  slab_max = std::min(slab_max, hi[along]);
  const auto index = [&](double metres) {
    return static_cast<int>(std::floor(metres / res + 1e-6));
  };
  const int u0 = index(lo[across]), v0 = index(lo.z());
  // The last voxel below each upper bound (a bound is a voxel face).
  const auto last = [&](double metres) {
    return static_cast<int>(std::ceil(metres / res - 1e-6)) - 1;
  };
  const int cols = std::max(1, last(hi[across]) - u0 + 1);
  const int rows = std::max(1, last(hi.z()) - v0 + 1);
  TopDownMap map;
  map.format = MapFormat::kOctree;
  map.cells = core::Grid<CellState>(rows, cols, CellState::kUnknown);
  map.cell_size = res;
  map.origin = {u0 * res, v0 * res};
  // Voxels whose centres lie in the slab, along the line of sight.
  Eigen::Vector3i box_lo(index(lo.x()), index(lo.y()), v0);
  Eigen::Vector3i box_hi(last(hi.x()), last(hi.y()), last(hi.z()));
  box_lo[along] = static_cast<int>(std::ceil(slab_min / res - 0.5));
  box_hi[along] = static_cast<int>(std::floor(slab_max / res - 0.5));
  if (box_lo[along] > box_hi[along]) return map;
  model.ForEachKnownBlock(
      box_lo, box_hi, [&](const Eigen::Vector3i& first, int n, bool occupied) {
        if (first[along] + n - 1 < box_lo[along] ||
            first[along] > box_hi[along]) {
          return;  // a coarse leaf beside the slab
        }
        const int c0 = std::max(0, first[across] - u0);
        const int c1 = std::min(cols - 1, first[across] + n - 1 - u0);
        const int r0 = std::max(0, first.z() - v0);
        const int r1 = std::min(rows - 1, first.z() + n - 1 - v0);
        for (int r = r0; r <= r1; ++r) {
          for (int c = c0; c <= c1; ++c) {
            CellState& s = map.cells.at({r, c});
            if (occupied) {
              s = CellState::kBlocked;
            } else if (s == CellState::kUnknown) {
              s = CellState::kFree;
            }
          }
        }
      });
  return map;
}

core::Grid<uint8_t> LoadBlockedGrid(const std::string& path) {
  const MapFormat format = DetectMapFormat(path);
  VOLOHM_THROW_UNLESS(format != MapFormat::kOctree,
                      path << ": expected a grid map (FrozenLake or Moving AI "
                              "'.map'), not an octree");
  return BlockedGridOf(path, format);
}

const char* MapFormatName(MapFormat format) {
  switch (format) {
    case MapFormat::kMovingAi:
      return "Moving AI map";
    case MapFormat::kOctree:
      return "OctoMap octree";
    case MapFormat::kMapServer:
      return "ROS map_server map";
    default:
      return "FrozenLake map";
  }
}

MapFormat DetectMapFormat(const std::string& path) {
  if (EndsWith(path, ".bt") || EndsWith(path, ".ot")) return MapFormat::kOctree;
  if (EndsWith(path, ".map")) return MapFormat::kMovingAi;
  if (EndsWith(path, ".yaml") || EndsWith(path, ".yml")) {
    return MapFormat::kMapServer;
  }
  return MapFormat::kFrozenLake;
}

void SliceOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(z_min) && std::isfinite(z_max) && z_min < z_max,
      "height band [" << z_min << ", " << z_max
                      << "] is invalid; expected z_min < z_max");
}

TopDownMap LoadTopDown(const std::string& path, const SliceOptions& slice) {
  slice.Validate();
  const MapFormat format = DetectMapFormat(path);
  if (format == MapFormat::kOctree)
    return OctreeTopDown(WorldModel::Load(path), slice);
  if (format == MapFormat::kMapServer) return MapServerTopDown(path);
  const core::Grid<uint8_t> blocked = BlockedGridOf(path, format);
  TopDownMap map;
  map.format = format;
  map.cells =
      core::Grid<CellState>(blocked.rows(), blocked.cols(), CellState::kFree);
  for (int i = 0; i < blocked.size(); ++i) {
    if (blocked[i]) map.cells[i] = CellState::kBlocked;
  }
  return map;
}

MapInfo DescribeMap(const std::string& path, const SliceOptions& slice) {
  MapInfo info;
  info.format = DetectMapFormat(path);
  TopDownMap top;
  if (info.format == MapFormat::kOctree) {
    const WorldModel model = WorldModel::Load(path, &info.octree_type);
    info.octree_nodes = model.num_nodes();
    info.octree_leaves = model.num_leaf_nodes();
    info.octree_occupied_leaves = model.num_occupied_leaves();
    model.Bounds(info.min, info.max);
    top = OctreeTopDown(model, slice);
  } else {
    top = LoadTopDown(path, slice);
    info.min = Eigen::Vector3d(top.origin.x(), top.origin.y(), 0);
    info.max =
        info.min +
        Eigen::Vector3d(top.cells.cols(), top.cells.rows(), 0) * top.cell_size;
  }
  info.resolution = top.cell_size;
  info.width = top.cells.cols();
  info.height = top.cells.rows();
  for (int i = 0; i < top.cells.size(); ++i) {
    switch (top.cells[i]) {
      case CellState::kBlocked:
        ++info.occupied;
        break;
      case CellState::kFree:
        ++info.free;
        break;
      default:
        ++info.unknown;
        break;
    }
  }
  return info;
}

std::string FormatMapInfo(const std::string& path, const MapInfo& info) {
  std::ostringstream out;
  out << path << ": " << MapFormatName(info.format) << "\n"
      << "  size        " << info.width << " x " << info.height
      << (info.format == MapFormat::kOctree ? " columns" : " cells") << "\n"
      << "  resolution  " << info.resolution << " m\n"
      << "  occupied    " << info.occupied << "\n"
      << "  free        " << info.free << "\n"
      << "  unknown     " << info.unknown << "\n"
      << "  bounds      [" << info.min.transpose() << "] to ["
      << info.max.transpose() << "] m\n";
  if (info.format == MapFormat::kOctree) {
    out << "  octree      " << info.octree_type
        << (info.octree_type == "OcTree" ? "" : " (read as occupancy)") << ", "
        << info.octree_nodes << " nodes, " << info.octree_leaves << " leaves, "
        << info.octree_occupied_leaves << " occupied leaves\n";
  }
  return out.str();
}

TopDownPicture DrawTopDown(const TopDownMap& map, int max_side) {
  const int rows = map.cells.rows(), cols = map.cells.cols();
  const int longer = std::max(rows, cols);
  // Whole pixels per cell when the map is small; cells sampled when it is
  // large.
  TopDownPicture picture{
      core::Image(1, 1), map,
      longer >= max_side ? static_cast<double>(max_side) / longer
                         : std::floor(static_cast<double>(max_side) / longer)};
  const double scale = picture.scale;
  const int width = std::max(1, static_cast<int>(cols * scale));
  const int height = std::max(1, static_cast<int>(rows * scale));
  // The pixels, their PNG rows and the compressed copy: about 10 bytes each.
  core::RequireMemory(10.0 * width * height,
                      "a picture of " + std::to_string(width) + " x " +
                          std::to_string(height) + " pixels");
  core::Image image(width, height);
  for (int y = 0; y < image.height(); ++y) {
    // Row 0 of an octree projection is its lowest y: draw north up.
    const int r =
        RowZeroIsSouth(map.format)
            ? rows - 1 - std::min(rows - 1, static_cast<int>(y / scale))
            : std::min(rows - 1, static_cast<int>(y / scale));
    for (int x = 0; x < image.width(); ++x) {
      const int c = std::min(cols - 1, static_cast<int>(x / scale));
      core::Rgb colour{160, 160, 160};
      if (map.cells.at({r, c}) == CellState::kBlocked) colour = {20, 20, 20};
      if (map.cells.at({r, c}) == CellState::kFree) colour = {250, 250, 250};
      image.at(x, y) = colour;
    }
  }
  picture.image = std::move(image);
  return picture;
}

Eigen::Vector2d TopDownPicture::PixelOf(const Eigen::Vector2d& xy) const {
  const double col = (xy.x() - map.origin.x()) / map.cell_size;
  const double row = (xy.y() - map.origin.y()) / map.cell_size;
  const double y = RowZeroIsSouth(map.format) ? map.cells.rows() - row : row;
  return {col * scale, y * scale};
}

void RenderTopDown(const TopDownMap& map, const std::string& png_path,
                   int max_side) {
  DrawTopDown(map, max_side).image.WritePng(png_path);
}

void RequireGridFitsOctree(int rows, int cols, const GridWorldOptions& world,
                           double resolution, const Eigen::Vector2d& origin) {
  const double half = OctreeHalfExtent(resolution);
  const Eigen::Vector2d far =
      origin + Eigen::Vector2d(cols, rows) * world.cell_size;
  const double reach =
      std::max(origin.cwiseAbs().maxCoeff(), far.cwiseAbs().maxCoeff());
  const double top = world.floor_z + world.obstacle_height;
  VOLOHM_THROW_UNLESS(
      reach < half && std::abs(world.floor_z) < half && std::abs(top) < half,
      "a grid of " << rows << " x " << cols << " cells of " << world.cell_size
                   << " m, " << world.obstacle_height << " m high, reaches "
                   << reach << " m from the origin and spans [" << world.floor_z
                   << ", " << top << "] m in height; an octree of "
                   << resolution << " m voxels holds only (-" << half << ", "
                   << half
                   << ") m on each axis (2^16 voxels); expected a coarser "
                      "resolution, smaller cells or lower obstacles");
  // Every voxel of the grid's height is set before the octree is pruned.
  const auto per_cell = [&](double metres) {
    return std::ceil(metres / resolution);
  };
  const double voxels = static_cast<double>(rows) * cols *
                        per_cell(world.cell_size) * per_cell(world.cell_size) *
                        per_cell(world.obstacle_height);
  std::ostringstream what;
  what << "an octree of " << rows << " x " << cols << " cells of "
       << world.cell_size << " m, " << world.obstacle_height << " m high, at "
       << resolution << " m voxels (" << core::Fixed(voxels, 0) << " voxels)";
  core::RequireMemory(voxels * kBytesPerOctreeVoxel, what.str());
}

WorldModel GridToOctree(const core::Grid<uint8_t>& blocked,
                        const GridWorldOptions& world, double resolution) {
  world.Validate();
  CheckOctreeResolution(resolution, "the octree resolution");
  RequireGridFitsOctree(blocked.rows(), blocked.cols(), world, resolution);
  WorldModelOptions options;
  options.resolution = resolution;
  WorldModel model(options);
  std::vector<Box> boxes[2];  // free, blocked
  for (int i = 0; i < blocked.size(); ++i) {
    boxes[blocked[i] != 0].push_back(CellBox(blocked.CellOf(i), world));
  }
  model.FillBoxes(boxes[0], WorldModel::Fill::kFree);
  model.FillBoxes(boxes[1], WorldModel::Fill::kOccupied);
  return model;
}

WorldModel MapServerWorldOctree(const std::string& path,
                                const GridWorldOptions& world) {
  return MapServerToOctree(MapServerTopDown(path), world,
                           /*unknown_blocked=*/true);
}

void ConvertMap(const std::string& in, const std::string& out,
                const SliceOptions& slice, const GridWorldOptions& world,
                double resolution) {
  const MapFormat from = DetectMapFormat(in);
  const MapFormat to = DetectMapFormat(out);
  if (to == MapFormat::kMapServer) {
    TopDownMap top = LoadTopDown(in, slice);
    // A grid's row r lies at y = r cells, as in its octree (GridToOctree):
    // the same world, whichever way it is converted. Cells of
    // world.cell_size metres.
    if (!RowZeroIsSouth(from)) top.cell_size = world.cell_size;
    WriteMapServerMap({top.cells, top.cell_size, top.origin}, out);
    return;
  }
  if (from == MapFormat::kMapServer && to == MapFormat::kOctree) {
    MapServerToOctree(MapServerTopDown(in), world).Save(out);
    return;
  }
  if (from != MapFormat::kOctree && to == MapFormat::kOctree) {
    world.Validate();
    GridToOctree(BlockedGridOf(in, from), world, resolution).Save(out);
    return;
  }
  VOLOHM_THROW_UNLESS(from == MapFormat::kOctree && to == MapFormat::kMovingAi,
                      "cannot convert "
                          << in << " (" << MapFormatName(from) << ") to " << out
                          << " (" << MapFormatName(to)
                          << "); expected a grid to .bt/.ot, .bt/.ot to .map, "
                             "any map to a map_server .yaml, or a .yaml to "
                             ".bt/.ot");
  const TopDownMap top = LoadTopDown(in, slice);
  MovingAiMap map;
  map.type = "octile";
  map.cells = core::Grid<char>(top.cells.rows(), top.cells.cols(), '@');
  for (int r = 0; r < top.cells.rows(); ++r) {
    for (int c = 0; c < top.cells.cols(); ++c) {
      // Moving AI row 0 is the top: the octree's highest y.
      const CellState s = top.cells.at({top.cells.rows() - 1 - r, c});
      map.cells.at({r, c}) = s == CellState::kFree      ? '.'
                             : s == CellState::kBlocked ? '@'
                                                        : 'O';
    }
  }
  core::WriteFileAtomically(out, FormatMovingAiMap(map));
}

}  // namespace volohm::mapping
