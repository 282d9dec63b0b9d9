// JSON output with nlohmann::json, written atomically.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace volohm::core {

// Writes `value` indented by two spaces. Non-finite numbers become null (JSON
// has no NaN).
void WriteJsonAtomically(const std::string& path, const nlohmann::json& value);

// A JSON number, or null when `value` is NaN or infinite.
nlohmann::json JsonNumber(double value);

}  // namespace volohm::core
