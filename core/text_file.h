#pragma once

#include <string>

namespace volohm::core {

// The whole file at `path`. Throws InputError "<path>: cannot open the <what>;
// ..." when it cannot be read.
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace volohm::core
