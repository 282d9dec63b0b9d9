// ROS map_server maps, as Nav2's map_server and map_saver and the ROS SLAM
// packages write them: a YAML file naming an image (8-bit PGM or PNG:
// mapping/map_image.h), its resolution, the pose of its lower-left pixel and
// the occupancy thresholds.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/grid.h"
#include "mapping/change_detector.h"

namespace volohm::mapping {

struct MapServerMap {
  // One state per pixel; row 0 is the image's bottom row (the lowest y).
  core::Grid<CellState> cells;
  double resolution = 0.05;                          // metres per pixel
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // lower-left corner
};

// Reads the YAML at `path` and the image it names (relative to the YAML's
// directory). Keys: image, resolution and origin [x, y, yaw] (required;
// yaw must be 0), negate (0 or 1, or a bool), occupied_thresh (0.65),
// free_thresh (0.196) and mode (trinary or scale; scale's in-between values
// are read as trinary ones, three states, and its pixels that are not
// opaque as unknown; raw is refused). A pixel's occupancy is
// (255 - value) / 255, or value / 255 with negate: above occupied_thresh it
// is blocked, below free_thresh free, unknown between. Errors name the file,
// the line and the key.
MapServerMap LoadMapServerMap(const std::string& path);

// Writes `map` as ROS's map_saver does: PATH (YAML, trinary, thresholds
// 0.65 and 0.196, so that unknown's 205 reads back unknown) and the PGM
// beside it (PATH with .pgm for .yaml): blocked 0, free 254, unknown 205.
void WriteMapServerMap(const MapServerMap& map, const std::string& path);

}  // namespace volohm::mapping
