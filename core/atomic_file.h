// Crash-safe file output: contents go to a temporary file beside the target,
// which is then renamed over it, so a reader never sees a half-written file.
#pragma once

#include <string>

namespace volohm::core {

// Writes `contents` to `path` atomically: to a new temporary beside it
// (created exclusively, never through a link planted under its name), every
// write, the flush, fsync and close checked, then renamed over `path`, and
// the directory synced (where it can be) so that the rename survives a power
// cut.
// Throws std::runtime_error naming the path on failure (a full disk
// included), leaving `path` as it was.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Creates `dir` and its parents if needed. Throws InputError naming the path on
// failure.
void EnsureDirectory(const std::string& dir);

}  // namespace volohm::core
