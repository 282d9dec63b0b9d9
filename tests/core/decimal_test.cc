#include "core/decimal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/check.h"
#include "core/json_file.h"

namespace volohm::core {
namespace {

using ::testing::HasSubstr;
using ::testing::Optional;

TEST(Decimal, ReadsPlainIntegers) {
  EXPECT_THAT(ParseDecimalInteger("0"), Optional(0));
  EXPECT_THAT(ParseDecimalInteger("42"), Optional(42));
  EXPECT_THAT(ParseDecimalInteger("-7"), Optional(-7));
  EXPECT_THAT(ParseDecimalInteger("9223372036854775807"),
              Optional(std::numeric_limits<int64_t>::max()));
  EXPECT_THAT(ParseDecimalInteger("-9223372036854775808"),
              Optional(std::numeric_limits<int64_t>::min()));
  EXPECT_THAT(ParseDecimalCount("18446744073709551615"),
              Optional(std::numeric_limits<uint64_t>::max()));
}

TEST(Decimal, RefusesWhatCLibrariesReadAsSomethingElse) {
  for (const char* text : {"", " ", "010", "00", "-0x1", "0x10", "0o7", "0b1",
                           "1e3", "2.5", "+1", "1 ", " 1", "1,000", "1_000",
                           "-", "9223372036854775808", "nan", "inf"}) {
    EXPECT_EQ(ParseDecimalInteger(text), std::nullopt) << "'" << text << "'";
  }
  for (const char* text : {"-1", "18446744073709551616", "010", ""}) {
    EXPECT_EQ(ParseDecimalCount(text), std::nullopt) << "'" << text << "'";
  }
}

TEST(Decimal, ReadsFiniteRealsOnly) {
  EXPECT_THAT(ParseDecimalReal("0.5"), Optional(0.5));
  EXPECT_THAT(ParseDecimalReal(".5"), Optional(0.5));
  EXPECT_THAT(ParseDecimalReal("-3"), Optional(-3.0));
  EXPECT_THAT(ParseDecimalReal("1e-3"), Optional(1e-3));
  EXPECT_THAT(ParseDecimalReal("2.E+2"), Optional(200.0));
  EXPECT_THAT(ParseDecimalReal("1e-400"), Optional(0.0));  // underflow is 0
  for (const char* text :
       {"", ".", "-", "e5", "1e", "1e+", "nan", "NaN", "inf", "-inf",
        "infinity", "0x1p3", "1e999", "010.5", "1.5.2", "1,5", " 1"}) {
    EXPECT_EQ(ParseDecimalReal(text), std::nullopt) << "'" << text << "'";
  }
}

TEST(Decimal, ProblemSaysWhatWasExpected) {
  EXPECT_EQ(DecimalProblem("3", "count"), "");
  EXPECT_THAT(DecimalProblem("-1", "count"), HasSubstr("integer >= 0"));
  EXPECT_THAT(DecimalProblem("010", "integer"), HasSubstr("no leading zero"));
  EXPECT_THAT(DecimalProblem("nan", "real"), HasSubstr("finite"));
}

TEST(ParseJsonObject, RefusesDuplicateKeysAtAnyDepth) {
  EXPECT_EQ(ParseJsonObject(R"({"a": {"b": 1}, "c": [{"b": 2}]})", "f.json",
                            "summary")
                .at("a")
                .at("b"),
            1);
  EXPECT_THAT(
      [] { ParseJsonObject(R"({"a": 1, "a": 2})", "f.json", "summary"); },
      ::testing::ThrowsMessage<InputError>(
          HasSubstr("f.json: key \"a\" appears twice in one object")));
  EXPECT_THAT(
      [] { ParseJsonObject(R"({"x": {"a": 1, "a": 2}})", "f.json", "log"); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("\"a\" appears twice")));
  EXPECT_THAT([] { ParseJsonObject("[1]", "f.json", "log"); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("f.json: the log is not a JSON object")));
}

}  // namespace
}  // namespace volohm::core
