// The images ROS map_server maps name: 8-bit PGM (P5 binary or P2 text) and
// PNG (any colour type and depth libpng reads). Decoded from bytes, so that
// the fuzzer can reach the decoders without files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace volohm::mapping {

struct MapImage {
  int width = 0;
  int height = 0;
  int max_value = 255;  // a PGM's header maximum; 255 for PNG
  // One grey value per pixel, row 0 the image's top row: a colour pixel's
  // mean over R, G and B, as map_server takes it.
  std::vector<uint8_t> grey;
  // One alpha per pixel, for PNGs with transparency; empty otherwise.
  std::vector<uint8_t> alpha;
};

// At most 2^15 pixels a side, and within the memory cap
// (core/memory_budget.h). Errors name `source` and what was expected.
MapImage DecodeMapImage(const std::string& bytes, const std::string& source);

}  // namespace volohm::mapping
