// Where the shared data lies (OctoMap's geb079, the Moving AI maps), found
// wherever volohm runs: not from the working directory alone.
#pragma once

#include <string>

namespace volohm::core {

// The first of these that is a directory: $VOLOHM_DATA_DIR (when set, it is
// the answer even if missing, so that a mistake shows); DATA beside an
// installed binary (BIN/../share/volohm/data); the `../shared/data` of the
// source tree this binary was built from; and, last, ../shared/data from the
// working directory. Flags that take a data directory default to it.
std::string DefaultDataDir();

}  // namespace volohm::core
