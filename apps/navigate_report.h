// What `volohm navigate --out` writes besides the summary: the CSV tables,
// the pictures, the report and the beliefs.
#pragma once

#include <string>
#include <vector>

#include "core/csv_table.h"
#include "navigation/run_navigation.h"

namespace volohm::apps {

// summary.json, trajectory.csv, episodes.csv, map.png, replay.html (a
// player of the run: apps/navigate_replay.h), (with gnuplot)
// traces.png, report.md and the beliefs the result kept
// (<controller>_belief_before.bt, _after.bt) into `dir`; returns the files
// written but the beliefs.
std::vector<std::string> WriteNavigateOutputs(
    const std::string& dir, const navigation::NavResult& result);

// episodes.csv's header, and one controller's rows (ground or flight).
core::CsvTable EpisodesTable();
void AddEpisodeRows(core::CsvTable& table, const std::string& controller,
                    const std::vector<navigation::NavEpisodeRecord>& episodes);

}  // namespace volohm::apps
