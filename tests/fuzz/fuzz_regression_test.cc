// Replays every fuzz input kept in the repository through its parser entry:
// the seed corpus (fuzz/corpus/<target>/) and every input a fuzzer once
// crashed or hung on (fuzz/regressions/<target>/, each fixed since). An entry
// may reject an input with InputError; a crash, another exception or a
// sanitizer report (in the ASan build) fails the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/text_file.h"
#include "fuzz/fuzz_entries.h"

namespace volohm::fuzz {
namespace {

namespace fs = std::filesystem;

class FuzzReplay : public ::testing::TestWithParam<NamedEntry> {};

int Replay(const fs::path& dir, Entry entry) {
  if (!fs::is_directory(dir)) return 0;
  int n = 0;
  for (const auto& file : fs::directory_iterator(dir)) {
    if (!file.is_regular_file()) continue;
    SCOPED_TRACE(file.path().string());
    entry(core::ReadTextFile(file.path().string(), "fuzz input"));
    ++n;
  }
  return n;
}

TEST_P(FuzzReplay, SeedsAndRegressionsParseOrAreRejected) {
  const fs::path root(VOLOHM_FUZZ_DIR);
  const int seeds = Replay(root / "corpus" / GetParam().name, GetParam().entry);
  Replay(root / "regressions" / GetParam().name, GetParam().entry);
  EXPECT_GT(seeds, 0) << "no seed corpus for " << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Parsers, FuzzReplay, ::testing::ValuesIn(Entries()),
                         [](const auto& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace volohm::fuzz
