#include "mapping/map_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/check.h"
#include "mapping/map_server.h"
#include "tests/temp_path.h"

namespace volohm::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A PNG of `width` x `height` pixels in libpng's `format` (its bytes per
// pixel in `pixels`), written with libpng itself.
std::string EncodePng(int width, int height, png_uint_32 format,
                      const std::vector<uint8_t>& pixels) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = width;
  png.height = height;
  png.format = format;
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&png, nullptr, &size, 0, pixels.data(),
                                        0, nullptr));
  std::string bytes(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&png, bytes.data(), &size, 0,
                                        pixels.data(), 0, nullptr));
  bytes.resize(size);
  return bytes;
}

TEST(MapImage, ReadsGreyAndColourPngsAsTheMeanOfTheirChannels) {
  const MapImage grey =
      DecodeMapImage(EncodePng(3, 1, PNG_FORMAT_GRAY, {0, 205, 254}), "g.png");
  EXPECT_EQ(grey.width, 3);
  EXPECT_EQ(grey.height, 1);
  EXPECT_EQ(grey.grey, (std::vector<uint8_t>{0, 205, 254}));
  EXPECT_TRUE(grey.alpha.empty());
  // Red, white, and a grey made of three channels.
  const MapImage colour = DecodeMapImage(
      EncodePng(3, 1, PNG_FORMAT_RGB, {255, 0, 0, 255, 255, 255, 30, 60, 90}),
      "c.png");
  EXPECT_EQ(colour.grey, (std::vector<uint8_t>{85, 255, 60}));
}

// map_server's scale mode reads a pixel that is not opaque as unknown;
// trinary mode ignores alpha.
TEST(MapImage, ScaleModeReadsTransparentPixelsAsUnknown) {
  const std::string dir = volohm::testing::FreshTempPath("map_image", "alpha");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/m.png", std::ios::binary)
      << EncodePng(2, 1, PNG_FORMAT_GA, {0, 255, 0, 128});
  for (const char* mode : {"trinary", "scale"}) {
    std::ofstream(dir + "/m.yaml")
        << "image: m.png\nresolution: 0.5\norigin: [0, 0, 0]\nmode: " << mode
        << "\n";
    const MapServerMap map = LoadMapServerMap(dir + "/m.yaml");
    EXPECT_EQ(map.cells.at({0, 0}), CellState::kBlocked) << mode;
    EXPECT_EQ(map.cells.at({0, 1}), std::string(mode) == "scale"
                                        ? CellState::kUnknown
                                        : CellState::kBlocked)
        << mode;
  }
}

// libpng's simplified reader would pass these through a gamma conversion,
// moving every pixel against the map's thresholds.
TEST(MapImage, RefusesSixteenBitPngs) {
  const std::vector<uint16_t> linear = {0, 40000, 65535};
  std::vector<uint8_t> bytes(linear.size() * 2);
  std::memcpy(bytes.data(), linear.data(), bytes.size());
  EXPECT_THAT(
      [&] {
        DecodeMapImage(
            EncodePng(3, 1, PNG_FORMAT_GRAY | PNG_FORMAT_FLAG_LINEAR, bytes),
            "deep.png");
      },
      ThrowsMessage<core::InputError>(HasSubstr("deep.png: a 16-bit PNG")));
}

TEST(MapImage, RefusesWhatIsNeitherPgmNorPng) {
  EXPECT_THAT([] { DecodeMapImage("GIF89a....", "m.gif"); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "m.gif: neither a PGM nor a PNG image (it starts 'GIF89a..'"
                  ")")));
  // A PNG signature, then garbage.
  EXPECT_THAT([] { DecodeMapImage("\x89PNG\r\n\x1a\nnot a png", "bad.png"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("bad.png: not a readable PNG")));
  // A header that promises more than the memory cap or 2^15 a side.
  std::string huge = EncodePng(1, 1, PNG_FORMAT_GRAY, {0});
  // IHDR's width is bytes 16-19: make it 40000.
  huge[16] = 0;
  huge[17] = 0;
  huge[18] = static_cast<char>(0x9c);
  huge[19] = 0x40;
  EXPECT_THAT([&] { DecodeMapImage(huge, "huge.png"); },
              ThrowsMessage<core::InputError>(HasSubstr("huge.png")));
}

}  // namespace
}  // namespace volohm::mapping
