// `--config FILE` for `volohm navigate`: YAML or JSON with the keys of
// NavConfigToJson (the `config` block of navigate's summary.json is accepted
// as it is). Unknown keys and wrongly typed values are errors that name the
// file, the line and the key.
//
//   seed: 1
//   episodes: 0              # post-event budget; 0: the scenario's
//   controllers: planner,learner,hybrid
//   local_radius: 2          # cells around a change (volitional-local)
//   rewards: {goal: 1.0, hazard: 0.0, step: 0.0}
//   planner: {time_limit: 1.0, iterations: 20000}
//   learner: {alpha: 0.5, gamma: 0.95, initial_q: 1.0}
//   volitional: {spike: 0.95, trigger: om-event, ...}
//   fixed / random / vdbe / ph_reset / dyna: as for `volohm replicate`
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "navigation/run_navigation.h"

namespace volohm::navigation {

// Applies the file's settings over `options` (the scenario is not among
// them: --scenario chooses it).
void LoadNavConfig(const std::string& path, NavOptions& options);
void ApplyNavConfig(const std::string& text, const std::string& source,
                    NavOptions& options);

nlohmann::json NavConfigToJson(const NavOptions& options);

}  // namespace volohm::navigation
