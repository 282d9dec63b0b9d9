// A stated cap on the memory a run's tables may need, checked before they are
// allocated: an oversized map or scenario is refused up front with the
// estimate, instead of exhausting the machine part-way through a sweep.
//
// The cap is 2 GiB, or VOLOHM_MEMORY_CAP_MB (a positive number of MiB) when
// that is set. Estimates count what grows with the input: Q tables and their
// companions, one per learner alive at once, and a belief octree filled over
// the whole map.
#pragma once

#include <string>

namespace volohm::core {

inline constexpr double kDefaultMemoryCapBytes = 2.0 * (1 << 30);

// The cap in bytes. Throws InputError when VOLOHM_MEMORY_CAP_MB is set but is
// not a positive number.
double MemoryCapBytes();

// Throws InputError "<what> needs about <estimate>, more than the memory cap
// of <cap> ..." when `bytes` exceeds the cap.
void RequireMemory(double bytes, const std::string& what);

// "1.50 GiB", "12.0 MiB", "512 B".
std::string FormatBytes(double bytes);

}  // namespace volohm::core
