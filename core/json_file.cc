#include "core/json_file.h"

#include <cmath>

#include "core/atomic_file.h"

namespace volohm::core {

void WriteJsonAtomically(const std::string& path, const nlohmann::json& value) {
  WriteFileAtomically(path, value.dump(2) + "\n");
}

nlohmann::json JsonNumber(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

nlohmann::json JsonInterval(const Interval& interval) {
  return nlohmann::json::array(
      {JsonNumber(interval.low), JsonNumber(interval.high)});
}

}  // namespace volohm::core
