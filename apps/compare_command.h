// `volohm compare`: learner, planner and hybrid recovery over a suite of
// scenarios and seeds, with statistics; resumable, shardable and mergeable.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace volohm::apps {

std::function<int()> AddCompareCommand(CLI::App& app);

}  // namespace volohm::apps
