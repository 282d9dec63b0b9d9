// `volohm tune --out DIR`: tuned.json, summary.json, report.md, fits.csv and
// the plots (surface.png: the fitted surface over the data; entropy_fits.png
// and return_fits.png: decay fits of sample traces).
#pragma once

#include <string>
#include <vector>

#include "experiments/tune/tune_summary.h"

namespace volohm::apps {

// Whether tuned.json is among the files: only for a recommended rate
// (tune::JudgeRecommendation) unless --write-anyway.
enum class TunedConfig { kWrite, kLeaveOut };

// Writes every file; returns the names written, in order.
std::vector<std::string> WriteTuneOutputs(const std::string& dir,
                                          const tune::TuneOutcome& outcome,
                                          TunedConfig tuned);

}  // namespace volohm::apps
