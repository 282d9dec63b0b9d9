#include "core/split.h"

#include <gtest/gtest.h>

namespace volohm::core {
namespace {

TEST(SplitCommaList, LeavesOutEmptyItems) {
  EXPECT_EQ(SplitCommaList("planner,learner:vdbe,hybrid"),
            (std::vector<std::string>{"planner", "learner:vdbe", "hybrid"}));
  EXPECT_EQ(SplitCommaList("a,,b,"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(SplitCommaList("").empty());
  EXPECT_TRUE(SplitCommaList(",,").empty());
}

}  // namespace
}  // namespace volohm::core
