#include "core/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volohm::core {
namespace {

TEST(CsvTable, QuotesFieldsThatNeedIt) {
  CsvTable t({"a", "b"});
  t.AddRow({"plain", "with,comma"});
  t.AddRow({"say \"hi\"", "x"});
  EXPECT_EQ(t.ToString(), "a,b\nplain,\"with,comma\"\n\"say \"\"hi\"\"\",x\n");
  EXPECT_EQ(t.num_rows(), 2);
}

TEST(CsvTable, FormatDoubleRoundTrips) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(std::stod(FormatDouble(1.0 / 3)), 1.0 / 3);
  EXPECT_EQ(FormatDouble(NAN), "nan");
  EXPECT_EQ(FormatDouble(-INFINITY), "-inf");
}

}  // namespace
}  // namespace volohm::core
