#include "core/image.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace volohm::core {

Image::Image(int width, int height, Rgb fill) : width_(width), height_(height) {
  VOLOHM_THROW_UNLESS(width > 0 && height > 0, "image size "
                                                   << width << "x" << height
                                                   << ", expected positive");
  pixels_.assign(static_cast<size_t>(width) * height, fill);
}

void Image::DrawDisc(double x, double y, double radius, Rgb colour) {
  const int x0 = std::max(0, static_cast<int>(std::floor(x - radius)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(x + radius)));
  const int y0 = std::max(0, static_cast<int>(std::floor(y - radius)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::ceil(y + radius)));
  for (int py = y0; py <= y1; ++py) {
    for (int px = x0; px <= x1; ++px) {
      const double dx = px + 0.5 - x, dy = py + 0.5 - y;
      if (dx * dx + dy * dy <= radius * radius) at(px, py) = colour;
    }
  }
}

void Image::DrawLine(double x0, double y0, double x1, double y1, Rgb colour,
                     double width) {
  // Discs every half pixel along the segment.
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(2 * length)));
  const double radius = std::max(0.5, width / 2);
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    DrawDisc(x0 + t * (x1 - x0), y0 + t * (y1 - y0), radius, colour);
  }
}

}  // namespace volohm::core
