#include "core/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "core/check.h"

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

// Streamed rows (past the writer's 64 KB buffer) give the bytes CsvTable
// gives.
TEST(CsvStreamWriter, WritesWhatCsvTableWrites) {
  const std::string path = testing::TempDir() + "/stream.csv";
  CsvTable table({"name", "value"});
  CsvStreamWriter stream(path, {"name", "value"});
  for (int i = 0; i < 20000; ++i) {
    const std::vector<std::string> row = {i % 7 ? "plain" : "a, \"quoted\"",
                                          std::to_string(i)};
    table.AddRow(row);
    stream.AddRow(row);
  }
  stream.Commit();
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), table.ToString());
}

// Fields given as numbers are written as std::to_string and FormatDouble
// write them, and text is quoted as CsvTable quotes it.
TEST(CsvStreamWriter, FormatsNumbersAsTheirStrings) {
  const std::string path = testing::TempDir() + "/fields.csv";
  CsvTable table({"text", "int", "long", "seed", "real"});
  CsvStreamWriter stream(path, {"text", "int", "long", "seed", "real"});
  const std::vector<double> reals = {0.1,  1.0 / 3, -2.5e-300, 1e21,
                                     -0.0, NAN,     INFINITY,  -INFINITY};
  for (size_t i = 0; i < reals.size(); ++i) {
    const std::string text = i % 2 ? "a, \"quoted\"" : "plain";
    const int integer = -17 * static_cast<int>(i);
    const int64_t wide = INT64_MIN + static_cast<int64_t>(i);
    const uint64_t seed = UINT64_MAX - i;  // half of all seeds are >= 2^63
    table.AddRow({text, std::to_string(integer), std::to_string(wide),
                  std::to_string(seed), FormatDouble(reals[i])});
    stream.AddRow({text, integer, wide, seed, reals[i]});
  }
  stream.Commit();
  std::ifstream in(path);
  std::stringstream read;
  read << in.rdbuf();
  EXPECT_EQ(read.str(), table.ToString());
}

TEST(CsvDocument, ReadsBackWhatCsvTableWrites) {
  const std::string path = ::testing::TempDir() + "/read_back.csv";
  CsvTable t({"name", "value"});
  t.AddRow({"plain", "1.5"});
  t.AddRow({"with, comma and \"quotes\"", "nan"});
  t.WriteAtomically(path);
  const CsvDocument doc = CsvDocument::Read(path);
  ASSERT_EQ(doc.num_rows(), 2);
  EXPECT_EQ(doc.Text(1, doc.Column("name")), "with, comma and \"quotes\"");
  EXPECT_DOUBLE_EQ(doc.Number(0, doc.Column("value")), 1.5);
  EXPECT_TRUE(std::isnan(doc.Number(1, 1)));
  try {
    doc.Integer(0, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: column 'value'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(doc.Column("missing"), InputError);
}

}  // namespace
}  // namespace volohm::core
