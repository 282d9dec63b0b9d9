// JSON output with nlohmann::json, written atomically.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "core/check.h"
#include "core/statistics.h"

namespace volohm::core {

// Writes `value` indented by two spaces. Non-finite numbers become null (JSON
// has no NaN).
void WriteJsonAtomically(const std::string& path, const nlohmann::json& value);

// `text` (from `source`, a path) as a JSON object. Throws InputError naming
// `source` when it is not valid JSON, not an object, or holds a key twice in
// one object (nlohmann alone keeps the last).
nlohmann::json ParseJsonObject(const std::string& text,
                               const std::string& source,
                               const std::string& what);

// A JSON number, or null when `value` is NaN or infinite.
nlohmann::json JsonNumber(double value);

// [low, high], each through JsonNumber.
nlohmann::json JsonInterval(const Interval& interval);

// `j` as an integer of type T. Throws InputError "<what> is <j>; expected an
// integer in [min, max]" unless `j` holds an integer in T's range (nlohmann's
// get<T>() converts a float or an out-of-range integer without a check,
// which is undefined behaviour for a float; found by fuzz/compare_logs).
template <typename T>
T JsonInteger(const nlohmann::json& j, const std::string& what) {
  static_assert(std::is_integral_v<T>);
  bool ok = false;
  if (j.is_number_unsigned()) {
    ok = j.get<uint64_t>() <=
         static_cast<uint64_t>(std::numeric_limits<T>::max());
  } else if (j.is_number_integer()) {
    const int64_t v = j.get<int64_t>();
    ok = v >= static_cast<int64_t>(std::numeric_limits<T>::min()) &&
         (v < 0 || static_cast<uint64_t>(v) <=
                       static_cast<uint64_t>(std::numeric_limits<T>::max()));
  }
  VOLOHM_THROW_UNLESS(ok, what << " is " << j.dump()
                               << "; expected an integer in ["
                               << +std::numeric_limits<T>::min() << ", "
                               << +std::numeric_limits<T>::max() << "]");
  return j.get<T>();
}

}  // namespace volohm::core
