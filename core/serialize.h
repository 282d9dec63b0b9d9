// Options structs list their keys once, in a `Serialize(Archive*)` member
// (after Drake's), and that one list both writes them (JsonWriter, here) and
// reads them (YamlReader, core/yaml_section.h):
//
//   template <typename Archive>
//   void Serialize(Archive* a) {
//     a->Visit("seed", seed);                        // a number, string, list
//     a->Visit("decay", decay, kDecayNames);         // an enum, by its name
//     a->Group("planner", [&](auto* g) {             // a nested mapping
//       g->Visit("iterations", planner_iterations);
//     });
//     a->Custom("controllers", write, read);         // its own spelling
//     a->InputOnly("threads", threads);              // read, never written
//   }
//
// `Custom` takes `write() -> nlohmann::json` and `read(const nlohmann::json&)`
// (which throws InputError without the file's name: the reader adds it).
// No archive here includes yaml-cpp.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/check.h"

namespace volohm::core {

// An enum's names in a config, in the order messages list them.
template <typename Enum>
using EnumNames = std::vector<std::pair<const char*, Enum>>;

template <typename Enum>
const char* NameOf(Enum value, const EnumNames<Enum>& names) {
  for (const auto& [name, e] : names) {
    if (e == value) return name;
  }
  VOLOHM_DEMAND(false && "every value of the enum has a name");
  return "";
}

// `j` as text for a message: bytes that are not UTF-8 (a config may hold
// any) become U+FFFD instead of throwing.
inline std::string JsonText(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The value named `name`, or none.
template <typename Enum>
std::optional<Enum> ValueNamed(const std::string& name,
                               const EnumNames<Enum>& names) {
  for (const auto& [n, e] : names) {
    if (name == n) return e;
  }
  return std::nullopt;
}

// Writes the keys into a JSON object.
class JsonWriter {
 public:
  template <typename T>
  void Visit(const char* key, const T& value) {
    json_[key] = value;
  }
  template <typename T>
  void Visit(const char* key, const std::optional<T>& value) {
    json_[key] = value ? nlohmann::json(*value) : nlohmann::json();
  }
  template <typename Enum>
  void Visit(const char* key, const Enum& value, const EnumNames<Enum>& names) {
    json_[key] = NameOf(value, names);
  }
  template <typename Enum>
  void Visit(const char* key, const std::optional<Enum>& value,
             const EnumNames<Enum>& names) {
    json_[key] =
        value ? nlohmann::json(NameOf(*value, names)) : nlohmann::json();
  }
  // A key that is read but not written: no result depends on it (threads).
  template <typename T>
  void InputOnly(const char*, const T&) {}
  template <typename Fill>
  void Group(const char* key, Fill&& fill) {
    JsonWriter group;
    fill(&group);
    json_[key] = std::move(group.json_);
  }
  template <typename Write, typename Read>
  void Custom(const char* key, Write&& write, Read&&) {
    json_[key] = write();
  }

  const nlohmann::json& json() const { return json_; }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

// The JSON of `options`' keys (a copy: Serialize visits mutable members).
template <typename Options>
nlohmann::json ToJson(Options options) {
  JsonWriter writer;
  options.Serialize(&writer);
  return writer.json();
}

}  // namespace volohm::core
