#include "core/check.h"

#include <cstdio>
#include <cstdlib>

namespace volohm::core {

void AbortWithMessage(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "volohm: %s:%d: %s\n", file, line, what.c_str());
  std::abort();
}

}  // namespace volohm::core
