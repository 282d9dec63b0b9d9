#include "apps/strict_numbers.h"

#include <string>

#include "core/decimal.h"

namespace volohm::apps {
namespace {

// CLI11's type name of a numeric option ("UINT", "INT" or "FLOAT", then
// ":" and its validators), as a kind of core::DecimalProblem.
const char* NumberKind(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  const auto starts = [&](const char* prefix) {
    return type.rfind(prefix, 0) == 0;
  };
  if (starts("UINT")) return "count";
  if (starts("INT")) return "integer";
  if (starts("FLOAT")) return "real";
  return nullptr;
}

}  // namespace

void MakeNumbersStrict(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const char* kind = NumberKind(*option);
    if (kind == nullptr || option->get_items_expected_max() == 0) continue;
    option->check(CLI::Validator(
        [kind](std::string& value) {
          const std::string problem = core::DecimalProblem(value, kind);
          return problem.empty() ? problem : "'" + value + "': " + problem;
        },
        ""));
  }
  for (CLI::App* sub : app.get_subcommands({})) MakeNumbersStrict(*sub);
}

}  // namespace volohm::apps
