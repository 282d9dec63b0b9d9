#include "core/memory_budget.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/check.h"
#include "core/text_table.h"

namespace volohm::core {

double MemoryCapBytes() {
  const char* text = std::getenv("VOLOHM_MEMORY_CAP_MB");
  if (text == nullptr || *text == '\0') return kDefaultMemoryCapBytes;
  char* end = nullptr;
  const double mib = std::strtod(text, &end);
  VOLOHM_THROW_UNLESS(*end == '\0' && std::isfinite(mib) && mib > 0,
                      "VOLOHM_MEMORY_CAP_MB = '"
                          << text << "'; expected a positive number of MiB");
  return mib * (1 << 20);
}

void RequireMemory(double bytes, const std::string& what) {
  const double cap = MemoryCapBytes();
  VOLOHM_THROW_UNLESS(
      bytes <= cap, what << " needs about " << FormatBytes(bytes)
                         << ", more than the memory cap of " << FormatBytes(cap)
                         << "; make the input smaller or coarser (or use "
                            "fewer threads), or raise the cap with "
                            "VOLOHM_MEMORY_CAP_MB");
}

std::string FormatBytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) {
    bytes /= 1024;
    ++u;
  }
  return Fixed(bytes, u == 0 ? 0 : (bytes < 10 ? 2 : 1)) + " " + units[u];
}

}  // namespace volohm::core
