#pragma once

namespace volohm::core {

// The `git describe --tags --always --dirty` of the source tree at build time.
const char* Version();

}  // namespace volohm::core
