#include "core/memory_budget.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include "core/check.h"

namespace volohm::core {
namespace {

using ::testing::HasSubstr;

TEST(MemoryBudget, FormatsBytes) {
  EXPECT_EQ(FormatBytes(512), "512 B");
  EXPECT_EQ(FormatBytes(1.5 * (1 << 30)), "1.50 GiB");
  EXPECT_EQ(FormatBytes(12 * (1 << 20)), "12.0 MiB");
}

TEST(MemoryBudget, RefusesAnEstimateOverTheCapWithBothFigures) {
  unsetenv("VOLOHM_MEMORY_CAP_MB");
  EXPECT_DOUBLE_EQ(MemoryCapBytes(), kDefaultMemoryCapBytes);
  EXPECT_NO_THROW(RequireMemory(1e9, "a small map"));
  EXPECT_THAT([] { RequireMemory(4.0 * (1 << 30), "map X"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr(
                  "map X needs about 4.00 GiB, more than the memory cap of "
                  "2.00 GiB")));
  setenv("VOLOHM_MEMORY_CAP_MB", "8192", 1);
  EXPECT_NO_THROW(RequireMemory(4.0 * (1 << 30), "map X"));
  setenv("VOLOHM_MEMORY_CAP_MB", "lots", 1);
  EXPECT_THAT([] { MemoryCapBytes(); },
              ::testing::ThrowsMessage<InputError>(
                  HasSubstr("VOLOHM_MEMORY_CAP_MB = 'lots'")));
  unsetenv("VOLOHM_MEMORY_CAP_MB");
}

}  // namespace
}  // namespace volohm::core
