// One Serialize list, written by JsonWriter and read by YamlReader.
#include "core/serialize.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/yaml_section.h"

namespace volohm::core {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

enum class Colour { kRed, kBlue };
const EnumNames<Colour> kColours = {{"red", Colour::kRed},
                                    {"blue", Colour::kBlue}};

struct Toy {
  int count = 3;
  std::string name = "toy";
  std::optional<double> limit;
  Colour colour = Colour::kRed;
  double inner_gain = 0.5;
  std::vector<int> cells = {1, 2};
  int threads = 1;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("count", count);
    a->Visit("name", name);
    a->Visit("limit", limit);
    a->Visit("colour", colour, kColours);
    a->Group("inner", [&](auto* g) { g->Visit("gain", inner_gain); });
    a->Custom(
        "cells", [&] { return nlohmann::json(cells); },
        [&](const nlohmann::json& j) {
          VOLOHM_THROW_UNLESS(j.is_array(),
                              "expected a list, got " << j.dump());
          cells = j.get<std::vector<int>>();
        });
    a->InputOnly("threads", threads);
  }
};

void Read(const std::string& text, Toy& toy) {
  ReadYamlInto(text, "toy.yaml", toy);
}

TEST(JsonWriter, WritesEveryKeyButTheInputOnlyOnes) {
  Toy toy;
  toy.limit = 2.5;
  toy.colour = Colour::kBlue;
  EXPECT_EQ(ToJson(toy), nlohmann::json::parse(R"({"count": 3, "name": "toy",
      "limit": 2.5, "colour": "blue", "inner": {"gain": 0.5},
      "cells": [1, 2]})"));
  EXPECT_TRUE(ToJson(Toy()).at("limit").is_null());
}

TEST(YamlReader, ReadsWhatTheWriterWrites) {
  Toy toy;
  toy.count = 9;
  toy.limit = 1.5;
  toy.colour = Colour::kBlue;
  toy.inner_gain = 0.25;
  toy.cells = {7};
  Toy read;
  Read(ToJson(toy).dump(), read);
  EXPECT_EQ(ToJson(read), ToJson(toy));
  Read("threads: 4\n", read);
  EXPECT_EQ(read.threads, 4);
}

TEST(YamlReader, NamesTheKeyTheLineAndWhatWasExpected) {
  Toy toy;
  EXPECT_THAT(
      [&] { Read("count: 1\ninner: {gian: 2}\n", toy); },
      ThrowsMessage<InputError>(AllOf(HasSubstr("toy.yaml:2"),
                                      HasSubstr("unknown key 'inner.gian'"),
                                      HasSubstr("expected one of gain"))));
  EXPECT_THAT([&] { Read("colour: green\n", toy); },
              ThrowsMessage<InputError>(
                  HasSubstr("key 'colour' has the value 'green'; expected one "
                            "of red, blue")));
  EXPECT_THAT([&] { Read("limit: high\n", toy); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("toy.yaml:1"),
                                              HasSubstr("expected a number"))));
  EXPECT_THAT([&] { Read("\n\ncells: 5\n", toy); },
              ThrowsMessage<InputError>(HasSubstr(
                  "toy.yaml:3: key 'cells': expected a list, got 5")));
}

TEST(YamlReader, NumbersAreDecimalFiniteAndInRange) {
  Toy toy;
  for (const char* text : {"count: 010\n", "count: 0x1f\n", "count: 1e3\n",
                           "count: \n", "count: 99999999999\n", "limit: .nan\n",
                           "limit: .inf\n", "limit: 0x1p3\n", "limit: [1]\n"}) {
    EXPECT_THAT([&] { Read(text, toy); },
                ThrowsMessage<InputError>(HasSubstr(": key '")))
        << text;
  }
  Read("count: -3\nlimit: 2.5e-1\n", toy);
  EXPECT_EQ(toy.count, -3);
  EXPECT_EQ(toy.limit, 0.25);
}

TEST(YamlReader, ADuplicateKeyNamesBothLines) {
  Toy toy;
  EXPECT_THAT(
      [&] { Read("count: 1\ninner: {gain: 2, gain: 3}\n", toy); },
      ThrowsMessage<InputError>(HasSubstr(
          "toy.yaml:2: key 'inner.gain' appears again (first at line 2)")));
  EXPECT_THAT(
      [] { YamlToJson(YAML::Load("a: 1\nb: 2\na: 3\n")); },
      ThrowsMessage<InputError>(HasSubstr(
          "'a' appears on line 1 and again on line 3; expected each key "
          "once")));
}

TEST(YamlToJson, QuotedScalarsStayStrings) {
  EXPECT_EQ(
      YamlToJson(YAML::Load("[3, '3', 2.5, true, auto, 010, .nan]")),
      nlohmann::json::parse(R"([3, "3", 2.5, true, "auto", "010", ".nan"])"));
}

}  // namespace
}  // namespace volohm::core
