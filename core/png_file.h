// A minimal PNG writer (8-bit RGB, zlib-compressed, one IDAT chunk), written
// atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace volohm::core {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

// `pixels` holds width * height colours, row by row from the top.
void WritePngAtomically(const std::string& path, int width, int height,
                        const std::vector<Rgb>& pixels);

}  // namespace volohm::core
