#include "core/json_file.h"

#include <cmath>
#include <set>
#include <vector>

#include "core/atomic_file.h"

namespace volohm::core {

void WriteJsonAtomically(const std::string& path, const nlohmann::json& value) {
  WriteFileAtomically(path, value.dump(2) + "\n");
}

nlohmann::json ParseJsonObject(const std::string& text,
                               const std::string& source,
                               const std::string& what) {
  using Event = nlohmann::json::parse_event_t;
  std::vector<std::set<std::string>> open_objects;  // their keys so far
  std::string duplicate;
  const auto check_keys = [&](int, Event event, nlohmann::json& parsed) {
    if (event == Event::object_start) open_objects.emplace_back();
    if (event == Event::object_end) open_objects.pop_back();
    if (event == Event::key && duplicate.empty() &&
        !open_objects.back().insert(parsed.get<std::string>()).second) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  const nlohmann::json j = nlohmann::json::parse(text, check_keys, false);
  VOLOHM_THROW_UNLESS(
      !j.is_discarded() && j.is_object(),
      source << ": the " << what << " is not a JSON object; expected {...}");
  VOLOHM_THROW_UNLESS(duplicate.empty(),
                      source << ": key \"" << duplicate
                             << "\" appears twice in one object of the " << what
                             << "; expected each key once");
  return j;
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
