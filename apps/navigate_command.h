// `volohm navigate`: a navigation demo in an OctoMap world with an Om event.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace volohm::apps {

std::function<int()> AddNavigateCommand(CLI::App& app);

}  // namespace volohm::apps
