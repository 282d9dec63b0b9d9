#include "core/png_file.h"

#include <zlib.h>

#include <stdexcept>

#include "core/atomic_file.h"
#include "core/check.h"

namespace volohm::core {
namespace {

void PutU32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out += static_cast<char>((v >> shift) & 0xff);
}

void Chunk(std::string& out, const char* type, const std::string& data) {
  PutU32(out, static_cast<uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  PutU32(out,
         static_cast<uint32_t>(crc32(
             0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
}

}  // namespace

void WritePngAtomically(const std::string& path, int width, int height,
                        const std::vector<Rgb>& pixels) {
  VOLOHM_THROW_UNLESS(
      width > 0 && height > 0 && width <= 65535 && height <= 65535,
      path << ": image size " << width << "x" << height
           << " is invalid; expected 1 to 65535 per side");
  VOLOHM_DEMAND(pixels.size() == static_cast<size_t>(width) * height);
  // Each row: filter byte 0 (none), then RGB triples.
  std::string raw;
  raw.reserve(static_cast<size_t>(height) * (3 * width + 1));
  for (int y = 0; y < height; ++y) {
    raw += '\0';
    for (int x = 0; x < width; ++x) {
      const Rgb& p = pixels[static_cast<size_t>(y) * width + x];
      raw += static_cast<char>(p.r);
      raw += static_cast<char>(p.g);
      raw += static_cast<char>(p.b);
    }
  }
  uLongf size = compressBound(raw.size());
  std::string compressed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&compressed[0]), &size,
                reinterpret_cast<const Bytef*>(raw.data()), raw.size(),
                6) != Z_OK) {
    throw std::runtime_error(path + ": PNG compression failed");
  }
  compressed.resize(size);
  std::string header;
  PutU32(header, static_cast<uint32_t>(width));
  PutU32(header, static_cast<uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00",
                        5);  // 8-bit, RGB, deflate, adaptive, none
  std::string png = "\x89PNG\r\n\x1a\n";
  Chunk(png, "IHDR", header);
  Chunk(png, "IDAT", compressed);
  Chunk(png, "IEND", "");
  WriteFileAtomically(path, png);
}

}  // namespace volohm::core
