// An 8-bit RGB raster with the few drawing calls the reports need (maps with
// paths on them), written as PNG.
#pragma once

#include <string>
#include <vector>

#include "core/png_file.h"

namespace volohm::core {

class Image {
 public:
  Image(int width, int height, Rgb fill = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  // Pixel (x, y), y down from the top row.
  Rgb& at(int x, int y) { return pixels_[static_cast<size_t>(y) * width_ + x]; }
  const std::vector<Rgb>& pixels() const { return pixels_; }

  // Pixel coordinates may be fractional and off the image; what falls outside
  // is clipped. `width` is the stroke in pixels.
  void DrawLine(double x0, double y0, double x1, double y1, Rgb colour,
                double width = 1.0);
  void DrawDisc(double x, double y, double radius, Rgb colour);

  void WritePng(const std::string& path) const {
    WritePngAtomically(path, width_, height_, pixels_);
  }

 private:
  int width_;
  int height_;
  std::vector<Rgb> pixels_;
};

}  // namespace volohm::core
