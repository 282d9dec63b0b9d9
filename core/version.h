#pragma once

namespace volohm::core {

// The `git describe --tags --always --dirty` of the source tree at build time.
const char* Version();

// The layout of the machine-readable outputs (summary.json, manifest.json),
// recorded as their "schema" key; raised when a reader would misread an older
// file. `volohm tune` reads only this schema.
inline constexpr int kOutputSchema = 1;

}  // namespace volohm::core
