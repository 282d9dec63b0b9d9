// Comma-separated lists on the command line ("planner,learner,hybrid").
#pragma once

#include <string>
#include <vector>

namespace volohm::core {

// The items of `text` split at commas, empty items left out ("a,,b," gives
// a and b).
std::vector<std::string> SplitCommaList(const std::string& text);

}  // namespace volohm::core
