// A parallel loop over indices. Each index runs exactly once; which thread runs
// it must not matter (derive seeds from the index, write results by index), so
// results do not depend on the thread count.
#pragma once

#include <functional>

namespace volohm::core {

// Calls body(i) for i in [0, n) on up to `threads` threads. The first exception
// thrown by a body stops the loop (indices not yet started are skipped) and is
// rethrown here.
void ParallelFor(int n, int threads, const std::function<void(int)>& body);

}  // namespace volohm::core
