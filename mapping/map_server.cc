#include "mapping/map_server.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/decimal.h"
#include "core/memory_budget.h"
#include "core/text_file.h"
#include "core/yaml_section.h"
#include "mapping/map_image.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

namespace fs = std::filesystem;

MapServerMap LoadMapServerMap(const std::string& path) {
  const YAML::Node root =
      core::ParseYaml(core::ReadTextFile(path, "map_server YAML"), path);
  std::string image, mode = "trinary";
  double resolution = 0, occupied = 0.65, free = 0.196;
  int negate = 0;
  std::vector<double> origin;
  core::WithYamlErrors(path, [&] {
    core::Section top(root, path, "");
    top.Require({"image", "resolution", "origin"})
        .Field("image", image)
        .Field("resolution", resolution)
        .Custom("negate",
                [&](const YAML::Node& n) {
                  // 0 or 1, as map_server writes it; Nav2 also takes a bool.
                  bool flag = false;
                  negate = YAML::convert<bool>::decode(n, flag)
                               ? flag
                               : core::YamlNumber<int>(n, path, "negate");
                })
        .Field("occupied_thresh", occupied)
        .Field("free_thresh", free)
        .Field("mode", mode)
        .Custom("origin",
                [&](const YAML::Node& o) {
                  VOLOHM_THROW_UNLESS(o.IsSequence() && o.size() == 3,
                                      core::Where(path, o)
                                          << ": key 'origin' expects [x, y, "
                                             "yaw]");
                  for (int i = 0; i < 3; ++i) {
                    origin.push_back(core::YamlNumber<double>(
                        o[i], path, "origin[" + std::to_string(i) + "]"));
                  }
                })
        .Apply();
  });
  CheckOctreeResolution(resolution, path + ": resolution");
  VOLOHM_THROW_UNLESS(origin[2] == 0,
                      path << ": origin's yaw is " << origin[2]
                           << "; expected 0 (rotated maps are not supported)");
  VOLOHM_THROW_UNLESS(negate == 0 || negate == 1,
                      path << ": negate = " << negate << "; expected 0 or 1");
  VOLOHM_THROW_UNLESS(0 <= free && free < occupied && occupied <= 1,
                      path << ": free_thresh " << free << ", occupied_thresh "
                           << occupied
                           << "; expected 0 <= free < occupied <= 1");
  VOLOHM_THROW_UNLESS(mode == "trinary" || mode == "scale",
                      path << ": mode '" << mode
                           << "'; expected trinary or scale (raw maps are not "
                              "supported)");
  const fs::path image_path = fs::path(image).is_absolute()
                                  ? fs::path(image)
                                  : fs::path(path).parent_path() / image;
  const MapImage image_pixels =
      DecodeMapImage(core::ReadTextFile(image_path.string(), "map image"),
                     image_path.string());
  const int width = image_pixels.width, height = image_pixels.height;
  MapServerMap map;
  map.resolution = resolution;
  map.origin = {origin[0], origin[1]};
  map.cells = core::Grid<CellState>(height, width, CellState::kUnknown);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      // Scale mode reads a pixel that is not opaque as unknown.
      if (mode == "scale" && !image_pixels.alpha.empty() &&
          image_pixels.alpha[i] < 255) {
        continue;
      }
      const double value =
          image_pixels.grey[i] * 255.0 / image_pixels.max_value;
      const double p = negate ? value / 255 : (255 - value) / 255;
      CellState& cell = map.cells.at({height - 1 - y, x});
      if (p > occupied) cell = CellState::kBlocked;
      if (p < free) cell = CellState::kFree;
    }
  }
  return map;
}

void WriteMapServerMap(const MapServerMap& map, const std::string& path) {
  const fs::path yaml(path);
  VOLOHM_THROW_UNLESS(yaml.extension() == ".yaml" || yaml.extension() == ".yml",
                      path << ": expected a .yaml path for a map_server map");
  const fs::path image = fs::path(yaml).replace_extension(".pgm");
  const int rows = map.cells.rows(), cols = map.cells.cols();
  std::string pgm = "P5\n# volohm\n" + std::to_string(cols) + " " +
                    std::to_string(rows) + "\n255\n";
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const CellState s = map.cells.at({rows - 1 - y, x});
      pgm += static_cast<char>(s == CellState::kBlocked ? 0
                               : s == CellState::kFree  ? 254
                                                        : 205);
    }
  }
  core::WriteFileAtomically(image.string(), pgm);
  std::ostringstream text;
  text << "image: " << YAML::Node(image.filename().string()) << "\n"
       << "mode: trinary\n"
       << "resolution: " << core::ShortestDecimal(map.resolution) << "\n"
       << "origin: [" << core::ShortestDecimal(map.origin.x()) << ", "
       << core::ShortestDecimal(map.origin.y()) << ", 0]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  core::WriteFileAtomically(path, text.str());
}

}  // namespace volohm::mapping
