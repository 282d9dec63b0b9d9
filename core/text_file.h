#pragma once

#include <cstddef>
#include <string>

namespace volohm::core {

// The largest input file any command reads: 512 MiB, and within the memory
// cap (core/memory_budget.h). A stream (a device, a FIFO) has no size to
// check first, and is read to 64 MiB at most.
inline constexpr size_t kMaxInputBytes = size_t{512} << 20;
inline constexpr size_t kMaxStreamBytes = size_t{64} << 20;

// The whole file at `path`, as bytes. The size is known before any is read:
// a regular file larger than kMaxInputBytes is refused from its size, and a
// device or FIFO (/dev/zero, a pipe) is read only up to kMaxStreamBytes.
// Throws InputError "<path>: cannot open the <what>; ..." when it cannot be
// read, "<path>: the <what> is a directory" for one, and "<path>: the <what>
// is N bytes, more than ..." when it is too large.
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace volohm::core
