// `volohm tune`: fits of the volitional decay from logged runs (--from) or a
// sweep it runs itself (--sweep), a tuned config, and a held-out check.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace volohm::apps {

std::function<int()> AddTuneCommand(CLI::App& app);

}  // namespace volohm::apps
