// A libFuzzer target: VOLOHM_FUZZ_ENTRY names the entry of fuzz_entries.h
// this binary feeds (one binary per target, see fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  volohm::fuzz::VOLOHM_FUZZ_ENTRY(
      std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
