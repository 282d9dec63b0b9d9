#include "core/text_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volohm::core {
namespace {

TEST(TextTable, PadsColumnsAndAlignsNumbersRight) {
  TextTable t({"name", "value"});
  t.AddRow({"alpha", "1.5"});
  t.AddRow({"b", "10.25"});
  EXPECT_EQ(t.Render(),
            "name   value\n------------\nalpha    1.5\nb      10.25\n");
}

TEST(TextTable, FixedFormatsSpecialValues) {
  EXPECT_EQ(Fixed(1.23456, 2), "1.23");
  EXPECT_EQ(Fixed(NAN, 2), "-");
  EXPECT_EQ(Fixed(INFINITY, 2), "inf");
}

}  // namespace
}  // namespace volohm::core
