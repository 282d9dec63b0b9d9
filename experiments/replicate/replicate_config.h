// `--config FILE` for `volohm replicate`: YAML or JSON with the keys of
// ConfigToJson (the `config` block of summary.json is accepted as it is).
// Unknown keys and wrongly typed values are errors that name the file and the
// key.
#pragma once

#include <string>

#include "experiments/replicate/replicate_options.h"

namespace volohm::replicate {

// Applies the file's settings over `options`.
void LoadReplicateConfig(const std::string& path, ReplicateOptions& options);

// Applies YAML/JSON text over `options`; `source` names it in errors.
void ApplyReplicateConfig(const std::string& text, const std::string& source,
                          ReplicateOptions& options);

}  // namespace volohm::replicate
