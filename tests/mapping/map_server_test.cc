#include "mapping/map_server.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/check.h"
#include "mapping/map_files.h"
#include "tests/temp_path.h"

namespace volohm::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using volohm::testing::FreshTempPath;

// A 3 x 2 map: top row 0 (occupied), 254 (free), 205 (unknown); bottom row
// 254, 0, 100 (p = 0.61: between the thresholds, unknown).
std::string WriteMap(const std::string& name, const std::string& yaml_extra,
                     bool text_pgm = false) {
  const std::string dir = FreshTempPath("map_server", name);
  std::filesystem::create_directories(dir);
  std::ofstream pgm(dir + "/m.pgm", std::ios::binary);
  if (text_pgm) {
    pgm << "P2\n# a comment\n3 2\n255\n0 254 205\n254 0 100\n";
  } else {
    pgm << "P5\n3 2\n255\n" << std::string("\x00\xfe\xcd\xfe\x00\x64", 6);
  }
  std::ofstream(dir + "/m.yaml")
      << "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n"
      << yaml_extra;
  return dir + "/m.yaml";
}

TEST(MapServer, ReadsTrinaryPixelsBottomRowFirst) {
  for (const bool text : {false, true}) {
    const MapServerMap map = LoadMapServerMap(WriteMap("trinary", "", text));
    ASSERT_EQ(map.cells.rows(), 2);
    ASSERT_EQ(map.cells.cols(), 3);
    EXPECT_EQ(map.resolution, 0.5);
    EXPECT_EQ(map.origin, Eigen::Vector2d(-1, 2));
    // Row 0 is the image's bottom row: the lowest y.
    EXPECT_EQ(map.cells.at({0, 0}), CellState::kFree);
    EXPECT_EQ(map.cells.at({0, 1}), CellState::kBlocked);
    EXPECT_EQ(map.cells.at({0, 2}), CellState::kUnknown);
    EXPECT_EQ(map.cells.at({1, 0}), CellState::kBlocked);
    EXPECT_EQ(map.cells.at({1, 1}), CellState::kFree);
    EXPECT_EQ(map.cells.at({1, 2}), CellState::kUnknown);
  }
}

TEST(MapServer, NegateAndThresholdsAreHonoured) {
  const MapServerMap negated =
      LoadMapServerMap(WriteMap("negate", "negate: 1\n"));
  EXPECT_EQ(negated.cells.at({1, 0}), CellState::kFree);
  EXPECT_EQ(negated.cells.at({1, 1}), CellState::kBlocked);
  const MapServerMap strict = LoadMapServerMap(
      WriteMap("thresholds", "occupied_thresh: 0.5\nfree_thresh: 0.1\n"));
  EXPECT_EQ(strict.cells.at({0, 2}), CellState::kBlocked);  // p = 0.61
  EXPECT_EQ(strict.cells.at({1, 2}), CellState::kUnknown);  // p = 0.196
}

TEST(MapServer, WritesWhatItReads) {
  const MapServerMap map = LoadMapServerMap(WriteMap("source", ""));
  const std::string out = FreshTempPath("map_server", "written.yaml");
  WriteMapServerMap(map, out);
  const MapServerMap read = LoadMapServerMap(out);
  EXPECT_EQ(read.cells, map.cells);
  EXPECT_EQ(read.resolution, map.resolution);
  EXPECT_EQ(read.origin, map.origin);
  std::filesystem::remove(out);
  std::filesystem::remove(FreshTempPath("map_server", "written.pgm"));
}

TEST(MapServer, RefusesWhatItCannotReadNamingIt) {
  const auto expect = [](const std::string& extra, const std::string& message) {
    const std::string path = WriteMap("bad", extra);
    EXPECT_THAT([&] { LoadMapServerMap(path); },
                ThrowsMessage<core::InputError>(HasSubstr(message)))
        << extra;
  };
  expect("mode: raw\n", "mode 'raw'; expected trinary or scale");
  expect("negate: 2\n", "negate = 2; expected 0 or 1");
  expect("free_thresh: 0.9\n", "expected 0 <= free < occupied <= 1");
  expect("image: other.pgm\n", "key 'image' appears again");
  const std::string dir = FreshTempPath("map_server", "broken");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/m.yaml")
      << "image: m.png\nresolution: 0.05\norigin: [0, 0, 0.5]\n";
  EXPECT_THAT([&] { LoadMapServerMap(dir + "/m.yaml"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("origin's yaw is 0.5; expected 0")));
  std::ofstream(dir + "/m.yaml")
      << "image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\n";
  std::ofstream(dir + "/m.png") << "\x89PNG\r\n";
  EXPECT_THAT([&] { LoadMapServerMap(dir + "/m.yaml"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("neither a PGM nor a PNG image")));
  std::ofstream(dir + "/m.yaml")
      << "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  std::ofstream(dir + "/m.pgm", std::ios::binary) << "P5\n4 4\n255\nab";
  EXPECT_THAT(
      [&] { LoadMapServerMap(dir + "/m.yaml"); },
      ThrowsMessage<core::InputError>(HasSubstr("its header promises 16")));
}

// A belief (here OctoMap's geb079) to map_server format and back: the
// occupied and free columns survive, where they were.
TEST(MapServer, AnOctreeConvertsToMapServerAndBack) {
  const std::string geb079 =
      std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt";
  const std::string yaml = FreshTempPath("map_server", "geb.yaml");
  const std::string bt = FreshTempPath("map_server", "geb.bt");
  ConvertMap(geb079, yaml, {}, {}, 0.1);
  ConvertMap(yaml, bt, {}, {}, 0.1);
  const MapInfo original = DescribeMap(geb079);
  const MapInfo server = DescribeMap(yaml);
  const MapInfo back = DescribeMap(bt);
  EXPECT_EQ(server.format, MapFormat::kMapServer);
  EXPECT_EQ(server.occupied, original.occupied);
  EXPECT_EQ(server.free, original.free);
  EXPECT_EQ(server.unknown, original.unknown);
  EXPECT_EQ(back.occupied, original.occupied);
  EXPECT_EQ(back.free, original.free);
  // Where they were: every occupied column of the original is occupied at
  // the same place in the round trip's projection.
  const TopDownMap a = LoadTopDown(geb079), b = LoadTopDown(bt);
  ASSERT_EQ(a.cell_size, b.cell_size);
  int checked = 0;
  for (int i = 0; i < a.cells.size(); ++i) {
    if (a.cells[i] != CellState::kBlocked) continue;
    const core::Cell cell = a.cells.CellOf(i);
    const Eigen::Vector2d centre =
        a.origin +
        (Eigen::Vector2d(cell.col, cell.row).array() + 0.5).matrix() *
            a.cell_size;
    const Eigen::Vector2d at = (centre - b.origin) / b.cell_size;
    const core::Cell there{static_cast<int>(std::floor(at.y())),
                           static_cast<int>(std::floor(at.x()))};
    ASSERT_TRUE(b.cells.Contains(there));
    EXPECT_EQ(b.cells.at(there), CellState::kBlocked);
    ++checked;
  }
  EXPECT_EQ(checked, original.occupied);
}

}  // namespace
}  // namespace volohm::mapping
