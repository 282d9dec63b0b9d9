// Reading YAML (and JSON, which YAML reads too) into options: one mapping at a
// time, each key dispatched to its handler. Unknown keys, missing required
// keys and values of the wrong type are InputErrors that name the file, the
// line and what was expected. Include it from .cc files only (the layers'
// config readers), so that yaml-cpp stays out of their public headers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/decimal.h"
#include "core/serialize.h"

namespace volohm::core {

// "file:line" of a node (yaml-cpp counts lines from 0), or the file alone
// when the node has no position.
inline std::string Where(const std::string& source, const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? source + ":" + std::to_string(line + 1) : source;
}

// Parses `text`; a syntax error names the line.
inline YAML::Node ParseYaml(const std::string& text,
                            const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    VOLOHM_THROW_UNLESS(false, source << ":" << e.mark.line + 1
                                      << ": not valid YAML or JSON: " << e.msg);
  }
  return {};
}

// Runs `read` (which walks YAML nodes) and turns any yaml-cpp exception it
// lets through into an InputError naming `source` and the line, so that no
// input reaches the user as anything but a message (found by fuzz/nav_config).
template <typename Read>
void WithYamlErrors(const std::string& source, Read&& read) {
  try {
    read();
  } catch (const YAML::Exception& e) {
    VOLOHM_THROW_UNLESS(false, source << ":" << e.mark.line + 1
                                      << ": unexpected YAML: " << e.msg);
  }
}

// The number a YAML scalar holds, read strictly (core/decimal.h: decimal
// only, finite) and checked against T's range. yaml-cpp alone reads "010"
// as octal and ".nan" as a number. `key` names the value in the error.
template <typename T>
T YamlNumber(const YAML::Node& value, const std::string& source,
             const std::string& key) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  using Limits = std::numeric_limits<T>;
  const std::string text = value.IsScalar() ? value.Scalar() : "";
  std::ostringstream expected;
  if constexpr (std::is_floating_point_v<T>) {
    if (const auto v = ParseDecimalReal(text);
        v && std::abs(*v) <= Limits::max()) {
      return static_cast<T>(*v);
    }
    expected << "a number: finite, in decimal";
  } else if constexpr (std::is_unsigned_v<T>) {
    if (const auto v = ParseDecimalCount(text); v && *v <= Limits::max()) {
      return static_cast<T>(*v);
    }
    expected << "an integer in [0, " << +Limits::max() << "], in decimal";
  } else {
    if (const auto v = ParseDecimalInteger(text);
        v && *v >= Limits::min() && *v <= Limits::max()) {
      return static_cast<T>(*v);
    }
    expected << "an integer in [" << +Limits::min() << ", " << +Limits::max()
             << "], in decimal";
  }
  VOLOHM_THROW_UNLESS(false, Where(source, value)
                                 << ": key '" << key << "' has the value '"
                                 << YAML::Dump(value) << "'; expected "
                                 << expected.str());
}

// Reads one mapping, dispatching each key to its handler; unknown keys are
// errors.
class Section {
 public:
  Section(const YAML::Node& node, std::string source, std::string prefix)
      : node_(node), source_(std::move(source)), prefix_(std::move(prefix)) {
    VOLOHM_THROW_UNLESS(node_.IsMap(),
                        Where(source_, node_)
                            << ": "
                            << (prefix_.empty() ? "the document" : prefix_)
                            << " is not a mapping; expected key: value pairs");
  }
  // Its handlers point at it until Apply().
  Section(const Section&) = delete;
  Section& operator=(const Section&) = delete;

  // Keys that must be present; Apply() names the first one missing.
  Section& Require(std::initializer_list<const char*> keys) {
    for (const char* key : keys) required_.insert(key);
    return *this;
  }

  template <typename T>
  Section& Field(const std::string& key, T& target) {
    handlers_[key] = [this, key, &target](const YAML::Node& value) {
      target = As<T>(value, key);
    };
    return *this;
  }

  Section& Custom(const std::string& key,
                  std::function<void(const YAML::Node&)> handler) {
    handlers_[key] = std::move(handler);
    return *this;
  }

  void Apply() {
    std::map<std::string, YAML::Node> seen;
    for (const auto& item : node_) {
      VOLOHM_THROW_UNLESS(
          item.first.IsScalar(),
          Where(source_, item.first)
              << ": a key of '" << (prefix_.empty() ? "the file" : prefix_)
              << "' is '" << YAML::Dump(item.first) << "'; expected a name");
      const std::string key = item.first.as<std::string>();
      const auto first = seen.find(key);
      VOLOHM_THROW_UNLESS(
          first == seen.end(),
          Where(source_, item.first)
              << ": key '" << Path(key) << "' appears again (first at line "
              << first->second.Mark().line + 1 << "); expected each key once");
      const auto handler = handlers_.find(key);
      VOLOHM_THROW_UNLESS(handler != handlers_.end(),
                          Where(source_, item.first)
                              << ": unknown key '" << Path(key)
                              << "'; expected one of " << KnownKeys());
      seen.emplace(key, item.first);
      handler->second(item.second);
    }
    for (const std::string& key : required_) {
      VOLOHM_THROW_UNLESS(seen.count(key), Where(source_, node_)
                                               << ": missing key '" << Path(key)
                                               << "'");
    }
  }

  std::string Path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  const std::string& source() const { return source_; }

  template <typename T>
  T As(const YAML::Node& value, const std::string& key) const {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      return YamlNumber<T>(value, source_, Path(key));
    }
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      VOLOHM_THROW_UNLESS(false, Where(source_, value)
                                     << ": key '" << Path(key)
                                     << "' has the value '" << YAML::Dump(value)
                                     << "'; expected " << TypeName<T>());
    }
  }

 private:
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    if constexpr (std::is_same_v<T, std::string>) return "a string";
    return "a list of strings";
  }

  std::string KnownKeys() const {
    std::string out;
    for (const auto& [k, h] : handlers_) out += (out.empty() ? "" : ", ") + k;
    return out;
  }

  const YAML::Node& node_;
  std::string source_;
  std::string prefix_;
  std::map<std::string, std::function<void(const YAML::Node&)>> handlers_;
  std::set<std::string> required_;
};

template <typename Enum>
inline Enum Choose(const Section& s, const std::string& key,
                   const YAML::Node& node, const EnumNames<Enum>& choices) {
  const std::string value = s.As<std::string>(node, key);
  if (const std::optional<Enum> e = ValueNamed(value, choices)) return *e;
  std::string names;
  for (const auto& [name, e] : choices) {
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  VOLOHM_THROW_UNLESS(false, Where(s.source(), node)
                                 << ": key '" << s.Path(key)
                                 << "' has the value '" << value
                                 << "'; expected one of " << names);
}

// A YAML (or JSON) node as JSON: mappings and sequences as they are; a
// quoted scalar is a string, an unquoted one the first of a decimal integer,
// a finite decimal number, true or false, and a string that it reads as (so
// "010" and ".nan" stay strings, and a reader expecting a number refuses
// them).
inline nlohmann::json YamlToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json out = nlohmann::json::object();
    std::map<std::string, int> lines;
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      const int line = item.first.Mark().line + 1;
      const auto [first, fresh] = lines.emplace(key, line);
      VOLOHM_THROW_UNLESS(fresh, "'" << key << "' appears on line "
                                     << first->second << " and again on line "
                                     << line << "; expected each key once");
      out[key] = YamlToJson(item.second);
    }
    return out;
  }
  if (node.IsSequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : node) out.push_back(YamlToJson(item));
    return out;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return text;  // quoted
  if (const auto integer = ParseDecimalInteger(text)) return *integer;
  if (const auto count = ParseDecimalCount(text)) return *count;
  if (const auto number = ParseDecimalReal(text)) return *number;
  bool flag = false;
  if (YAML::convert<bool>::decode(node, flag)) return flag;
  return text;
}

// Reads the keys of an options struct's Serialize (core/serialize.h) from
// one mapping: each key registers its handler on `section`, which the caller
// applies (so unknown and mistyped keys name the file and the line).
class YamlReader {
 public:
  explicit YamlReader(Section& section) : section_(section) {}
  // Its handlers point at it until the section is applied.
  YamlReader(const YamlReader&) = delete;
  YamlReader& operator=(const YamlReader&) = delete;

  template <typename T>
  void Visit(const char* key, T& value) {
    section_.Field(key, value);
  }
  // An unset optional is written as null, and null reads back as unset.
  template <typename T>
  void Visit(const char* key, std::optional<T>& value) {
    section_.Custom(key, [this, key, &value](const YAML::Node& node) {
      if (node.IsNull()) {
        value.reset();
      } else {
        value = section_.As<T>(node, key);
      }
    });
  }
  template <typename Enum>
  void Visit(const char* key, Enum& value, const EnumNames<Enum>& names) {
    section_.Custom(key, [this, key, &value, names](const YAML::Node& node) {
      value = ChooseName(key, node, names);
    });
  }
  template <typename Enum>
  void Visit(const char* key, std::optional<Enum>& value,
             const EnumNames<Enum>& names) {
    section_.Custom(key, [this, key, &value, names](const YAML::Node& node) {
      if (node.IsNull()) {
        value.reset();
      } else {
        value = ChooseName(key, node, names);
      }
    });
  }
  template <typename T>
  void InputOnly(const char* key, T& value) {
    Visit(key, value);
  }
  template <typename Fill>
  void Group(const char* key, Fill fill) {
    section_.Custom(key, [this, key, fill](const YAML::Node& node) {
      Section group(node, section_.source(), section_.Path(key));
      YamlReader reader(group);
      fill(&reader);
      group.Apply();
    });
  }
  template <typename Write, typename Read>
  void Custom(const char* key, Write&&, Read read) {
    section_.Custom(key, [this, key, read](const YAML::Node& node) {
      try {
        read(YamlToJson(node));
      } catch (const InputError& e) {
        throw InputError(Where(section_.source(), node) + ": key '" +
                         section_.Path(key) + "': " + e.what());
      } catch (const nlohmann::json::exception& e) {
        throw InputError(Where(section_.source(), node) + ": key '" +
                         section_.Path(key) +
                         "': unexpected value: " + e.what());
      }
    });
  }

 private:
  template <typename Enum>
  Enum ChooseName(const char* key, const YAML::Node& node,
                  const EnumNames<Enum>& names) const {
    return Choose(section_, key, node, names);
  }

  Section& section_;
};

// Applies the keys `text` holds over `options` (an options struct with a
// Serialize, core/serialize.h); keys left out keep their values. Errors
// name `source`, the line and the key.
template <typename Options>
void ReadYamlInto(const std::string& text, const std::string& source,
                  Options& options) {
  const YAML::Node root = ParseYaml(text, source);
  if (root.IsNull()) return;
  Section top(root, source, "");
  YamlReader reader(top);
  options.Serialize(&reader);
  WithYamlErrors(source, [&] { top.Apply(); });
}

}  // namespace volohm::core
