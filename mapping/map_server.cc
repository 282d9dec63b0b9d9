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
#include "mapping/world_model.h"

namespace volohm::mapping {
namespace {

namespace fs = std::filesystem;

struct Pgm {
  int width = 0;
  int height = 0;
  int max_value = 255;
  std::vector<uint8_t> pixels;  // row 0 the image's top row
};

// The next header token of a PGM, skipping blanks and # comments.
std::string PgmToken(const std::string& bytes, size_t& at) {
  for (;;) {
    while (at < bytes.size() &&
           std::isspace(static_cast<unsigned char>(bytes[at])))
      ++at;
    if (at < bytes.size() && bytes[at] == '#') {
      while (at < bytes.size() && bytes[at] != '\n') ++at;
      continue;
    }
    break;
  }
  const size_t start = at;
  while (at < bytes.size() &&
         !std::isspace(static_cast<unsigned char>(bytes[at])))
    ++at;
  return bytes.substr(start, at - start);
}

int PgmNumber(const std::string& bytes, size_t& at, const std::string& path,
              const char* what, int most) {
  const std::string token = PgmToken(bytes, at);
  const std::optional<int64_t> n = core::ParseDecimalInteger(token);
  VOLOHM_THROW_UNLESS(n && *n >= 1 && *n <= most,
                      path << ": the PGM header's " << what << " is '" << token
                           << "'; expected 1 to " << most);
  return static_cast<int>(*n);
}

// P5 (binary) or P2 (text) PGM of 8-bit pixels.
Pgm ReadPgm(const std::string& path) {
  const std::string bytes = core::ReadTextFile(path, "map image");
  size_t at = 0;
  const std::string magic = PgmToken(bytes, at);
  VOLOHM_THROW_UNLESS(magic == "P5" || magic == "P2",
                      path << ": not a PGM image (it starts '"
                           << magic.substr(0, 8)
                           << "'); expected P5 or P2 (map_server's PGM; save "
                              "PNG maps as PGM)");
  Pgm pgm;
  pgm.width = PgmNumber(bytes, at, path, "width", 1 << 15);
  pgm.height = PgmNumber(bytes, at, path, "height", 1 << 15);
  pgm.max_value = PgmNumber(bytes, at, path, "maximum value", 255);
  const size_t count = static_cast<size_t>(pgm.width) * pgm.height;
  core::RequireMemory(count * (sizeof(uint8_t) + sizeof(CellState)),
                      path + " (" + std::to_string(pgm.width) + " x " +
                          std::to_string(pgm.height) + " pixels)");
  pgm.pixels.reserve(count);
  if (magic == "P5") {
    ++at;  // the one blank after the maximum value
    VOLOHM_THROW_UNLESS(bytes.size() >= at + count,
                        path << ": the image holds "
                             << bytes.size() - std::min(at, bytes.size())
                             << " bytes of pixels; its header promises "
                             << count);
    for (size_t i = 0; i < count; ++i) {
      const int v = static_cast<unsigned char>(bytes[at + i]);
      VOLOHM_THROW_UNLESS(v <= pgm.max_value,
                          path << ": pixel " << i << " is " << v
                               << "; the header's maximum is "
                               << pgm.max_value);
      pgm.pixels.push_back(static_cast<uint8_t>(v));
    }
  } else {
    for (size_t i = 0; i < count; ++i) {
      const std::string token = PgmToken(bytes, at);
      const std::optional<int64_t> v = core::ParseDecimalInteger(token);
      VOLOHM_THROW_UNLESS(v && *v >= 0 && *v <= pgm.max_value,
                          path << ": pixel " << i << " is '" << token
                               << "'; expected 0 to " << pgm.max_value);
      pgm.pixels.push_back(static_cast<uint8_t>(*v));
    }
  }
  return pgm;
}

}  // namespace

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
  const Pgm pgm = ReadPgm(image_path.string());
  MapServerMap map;
  map.resolution = resolution;
  map.origin = {origin[0], origin[1]};
  map.cells = core::Grid<CellState>(pgm.height, pgm.width, CellState::kUnknown);
  for (int y = 0; y < pgm.height; ++y) {
    for (int x = 0; x < pgm.width; ++x) {
      const double value = pgm.pixels[static_cast<size_t>(y) * pgm.width + x] *
                           255.0 / pgm.max_value;
      const double p = negate ? value / 255 : (255 - value) / 255;
      CellState& cell = map.cells.at({pgm.height - 1 - y, x});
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
