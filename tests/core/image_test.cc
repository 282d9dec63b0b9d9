#include "core/image.h"

#include <gtest/gtest.h>

#include "core/check.h"

namespace volohm::core {
namespace {

bool IsRed(const Rgb& c) { return c.r == 255 && c.g == 0 && c.b == 0; }

TEST(Image, DrawsLinesAndDiscsAndClipsAtTheEdges) {
  Image image(10, 5);
  image.DrawLine(-3, 2.5, 20, 2.5, {255, 0, 0});  // runs off both sides
  for (int x = 0; x < 10; ++x) EXPECT_TRUE(IsRed(image.at(x, 2))) << x;
  EXPECT_FALSE(IsRed(image.at(5, 0)));
  image.DrawDisc(0, 0, 1.5, {255, 0, 0});
  EXPECT_TRUE(IsRed(image.at(0, 0)));
  EXPECT_FALSE(IsRed(image.at(3, 0)));
}

TEST(Image, RejectsAnEmptySize) { EXPECT_THROW(Image(0, 3), InputError); }

}  // namespace
}  // namespace volohm::core
