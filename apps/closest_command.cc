#include "apps/closest_command.h"

#include <algorithm>
#include <vector>

namespace volohm::apps {
namespace {

// The edit distance between `a` and `b` (insertions, deletions, changes).
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string UnknownCommandMessage(CLI::App& app, int argc, char** argv) {
  CLI::App* level = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    const std::vector<CLI::App*> subs = level->get_subcommands({});
    if (subs.empty() || word.empty() || word[0] == '-') return "";
    CLI::App* match = nullptr;
    CLI::App* closest = nullptr;
    size_t best = std::string::npos;
    for (CLI::App* sub : subs) {
      if (sub->get_name() == word) match = sub;
      const size_t d = EditDistance(word, sub->get_name());
      if (d < best) best = d, closest = sub;
    }
    if (match == nullptr) {
      // A suggestion only when it is near: within a third of the word.
      const bool near = best <= std::max<size_t>(1, word.size() / 3);
      return "unknown command '" + word + "'" +
             (near ? "; did you mean '" + closest->get_name() + "'?" : "") +
             " (see --help)";
    }
    level = match;
  }
  return "";
}

}  // namespace volohm::apps
