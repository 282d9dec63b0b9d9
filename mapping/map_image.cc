#include "mapping/map_image.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <optional>

#include "core/check.h"
#include "core/decimal.h"
#include "core/memory_budget.h"
#include "mapping/change_detector.h"

namespace volohm::mapping {
namespace {

constexpr int kMaxSide = 1 << 15;

// Checks that a map of `width` x `height` cells fits the memory cap (its
// pixels and its states) and returns the count.
size_t RequirePixels(int width, int height, const std::string& path) {
  const size_t count = static_cast<size_t>(width) * height;
  core::RequireMemory(count * (2 * sizeof(uint8_t) + sizeof(CellState)),
                      path + " (" + std::to_string(width) + " x " +
                          std::to_string(height) + " pixels)");
  return count;
}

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
MapImage DecodePgm(const std::string& bytes, const std::string& path) {
  size_t at = 0;
  const std::string magic = PgmToken(bytes, at);
  MapImage pgm;
  pgm.width = PgmNumber(bytes, at, path, "width", kMaxSide);
  pgm.height = PgmNumber(bytes, at, path, "height", kMaxSide);
  pgm.max_value = PgmNumber(bytes, at, path, "maximum value", 255);
  const size_t count = RequirePixels(pgm.width, pgm.height, path);
  pgm.grey.reserve(count);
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
      pgm.grey.push_back(static_cast<uint8_t>(v));
    }
  } else {
    for (size_t i = 0; i < count; ++i) {
      const std::string token = PgmToken(bytes, at);
      const std::optional<int64_t> v = core::ParseDecimalInteger(token);
      VOLOHM_THROW_UNLESS(v && *v >= 0 && *v <= pgm.max_value,
                          path << ": pixel " << i << " is '" << token
                               << "'; expected 0 to " << pgm.max_value);
      pgm.grey.push_back(static_cast<uint8_t>(*v));
    }
  }
  return pgm;
}

// The gAMA chunk's value (gamma x 100000), if the PNG has one before its
// pixels. libpng's simplified reader converts pixel values from any gamma
// but sRGB's (45455), which would move a map's thresholds.
std::optional<uint32_t> PngGamma(const std::string& bytes) {
  const auto u32 = [&](size_t at) {
    return static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24 |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1]))
               << 16 |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2]))
               << 8 |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  for (size_t at = 8; at + 8 <= bytes.size();) {
    const uint32_t length = u32(at);
    const std::string type = bytes.substr(at + 4, 4);
    if (type == "IDAT" || type == "IEND") break;
    if (type == "gAMA" && length == 4 && at + 12 <= bytes.size()) {
      return u32(at + 8);
    }
    if (length > bytes.size()) break;  // libpng names the broken file
    at += 12 + static_cast<size_t>(length);
  }
  return std::nullopt;
}

// Any PNG, through libpng's simplified API, as RGBA: grey is the mean of
// R, G and B; alpha is kept when the file has any.
MapImage DecodePng(const std::string& bytes, const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  VOLOHM_THROW_UNLESS(
      png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()),
      path << ": not a readable PNG (" << png.message << ")");
  // From here every exit frees libpng's state.
  struct Free {
    png_image* image;
    ~Free() { png_image_free(image); }
  } free_on_exit{&png};
  VOLOHM_THROW_UNLESS(png.width >= 1 && png.width <= kMaxSide &&
                          png.height >= 1 && png.height <= kMaxSide,
                      path << ": the PNG is " << png.width << " x "
                           << png.height << " pixels; expected 1 to "
                           << kMaxSide << " a side");
  VOLOHM_THROW_UNLESS((png.format & PNG_FORMAT_FLAG_LINEAR) == 0,
                      path << ": a 16-bit PNG; expected 8 bits a channel, as "
                              "map_server's images (libpng would read it "
                              "through a gamma conversion)");
  const std::optional<uint32_t> gamma = PngGamma(bytes);
  VOLOHM_THROW_UNLESS(!gamma || (*gamma >= 45000 && *gamma <= 46000),
                      path << ": the PNG declares gamma "
                           << (gamma ? *gamma / 100000.0 : 0)
                           << "; expected none or sRGB's 0.45455 (another "
                              "would shift every pixel against the map's "
                              "thresholds)");
  MapImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  const size_t count = RequirePixels(image.width, image.height, path);
  const bool has_alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> rgba(4 * count);
  VOLOHM_THROW_UNLESS(
      png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr),
      path << ": the PNG's pixels cannot be read (" << png.message << ")");
  image.grey.resize(count);
  if (has_alpha) image.alpha.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* p = &rgba[4 * i];
    image.grey[i] = static_cast<uint8_t>((p[0] + p[1] + p[2] + 1) / 3);
    if (has_alpha) image.alpha[i] = p[3];
  }
  return image;
}

}  // namespace

MapImage DecodeMapImage(const std::string& bytes, const std::string& source) {
  const std::string png_signature = "\x89PNG\r\n\x1a\n";
  if (bytes.compare(0, png_signature.size(), png_signature) == 0) {
    return DecodePng(bytes, source);
  }
  size_t at = 0;
  const std::string magic = PgmToken(bytes, at);
  VOLOHM_THROW_UNLESS(magic == "P5" || magic == "P2",
                      source << ": neither a PGM nor a PNG image (it starts '"
                             << magic.substr(0, 8)
                             << "'); expected map_server's PGM (P5 or P2) or "
                                "a PNG");
  return DecodePgm(bytes, source);
}

}  // namespace volohm::mapping
