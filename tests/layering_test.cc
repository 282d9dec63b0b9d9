// DESIGN.md's layers, checked on the source tree: a file includes only its
// own layer and the layers below it, a layer's internal/ headers are included
// by that layer alone, and no public header includes OMPL, FCL, OctoMap or
// Ceres. The link lines enforce most of this too; this test names the file
// and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace volohm {
namespace {

namespace fs = std::filesystem;

// Each layer's folder and the layers it may include (itself aside), closed
// under "below".
const std::map<std::string, std::set<std::string>>& Layers() {
  static const auto* layers = new std::map<std::string, std::set<std::string>>{
      {"core", {}},
      {"mapping", {"core"}},
      {"planning", {"mapping", "core"}},
      {"learning", {"core"}},
      {"navigation", {"learning", "planning", "mapping", "core"}},
      {"experiments/replicate", {"learning", "core"}},
      {"experiments/compare",
       {"navigation", "learning", "planning", "mapping", "core"}},
      {"experiments/tune",
       {"experiments/compare", "experiments/replicate", "navigation",
        "learning", "planning", "mapping", "core"}},
      {"apps",
       {"experiments/tune", "experiments/compare", "experiments/replicate",
        "navigation", "learning", "planning", "mapping", "core"}},
      {"python",
       {"experiments/tune", "experiments/compare", "experiments/replicate",
        "navigation", "learning", "planning", "mapping", "core"}},
  };
  return *layers;
}

// The layer of a repository path ("experiments/tune/tune_data.h" ->
// "experiments/tune"), or "" for a path in none.
std::string LayerOf(const std::string& path) {
  std::string best;
  for (const auto& [layer, below] : Layers()) {
    if (path.rfind(layer + "/", 0) == 0 && layer.size() > best.size()) {
      best = layer;
    }
  }
  return best;
}

struct Include {
  std::string file;  // repository path of the including file
  int line = 0;
  std::string target;  // what it includes, as written
  bool angled = false;
};

std::vector<Include> IncludesUnder(const fs::path& root,
                                   const std::string& layer) {
  static const std::regex kInclude(R"(^\s*#\s*include\s*([<"])([^">]+)[">])");
  std::vector<Include> out;
  for (const auto& entry : fs::recursive_directory_iterator(root / layer)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
    const std::string file = fs::relative(entry.path(), root).string();
    if (LayerOf(file) != layer) continue;  // a sub-layer's own file
    std::ifstream in(entry.path());
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) {
      std::smatch m;
      if (std::regex_search(text, m, kInclude)) {
        out.push_back({file, n, m[2].str(), m[1].str() == "<"});
      }
    }
  }
  return out;
}

std::string Where(const Include& include) {
  return include.file + ":" + std::to_string(include.line) + " includes " +
         include.target;
}

class Layering : public ::testing::Test {
 protected:
  const fs::path root_ = VOLOHM_ROOT;
};

TEST_F(Layering, EveryLayerFolderExists) {
  for (const auto& [layer, below] : Layers()) {
    EXPECT_TRUE(fs::is_directory(root_ / layer)) << layer;
  }
}

// "file:line includes X" for every include of `root` that climbs.
std::vector<std::string> ClimbingIncludes(const fs::path& root) {
  std::vector<std::string> violations;
  for (const auto& [layer, below] : Layers()) {
    if (!fs::is_directory(root / layer)) continue;
    for (const Include& include : IncludesUnder(root, layer)) {
      if (include.angled) continue;
      const std::string target = LayerOf(include.target);
      if (target.empty() || target == layer || below.count(target)) continue;
      violations.push_back(Where(include) + " (" + layer + " may include " +
                           layer + " and the layers below it)");
    }
  }
  return violations;
}

TEST_F(Layering, NoFileIncludesALayerAboveItsOwn) {
  EXPECT_THAT(ClimbingIncludes(root_), ::testing::IsEmpty());
}

TEST_F(Layering, InternalHeadersStayInTheirLayer) {
  std::vector<std::string> violations;
  for (const auto& [layer, below] : Layers()) {
    for (const Include& include : IncludesUnder(root_, layer)) {
      const size_t internal = include.target.find("/internal/");
      if (include.angled || internal == std::string::npos) continue;
      if (include.target.substr(0, internal) != layer) {
        violations.push_back(Where(include));
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

TEST_F(Layering, PublicHeadersIncludeNoPlannerMapOrSolverLibrary) {
  static const std::regex kHeavy(R"(^(ompl|fcl|octomap|ceres)/)");
  std::vector<std::string> violations;
  for (const auto& [layer, below] : Layers()) {
    for (const Include& include : IncludesUnder(root_, layer)) {
      const bool header =
          include.file.size() > 2 &&
          include.file.compare(include.file.size() - 2, 2, ".h") == 0;
      if (!header || include.file.find("/internal/") != std::string::npos) {
        continue;
      }
      if (include.angled && std::regex_search(include.target, kHeavy)) {
        violations.push_back(Where(include));
      }
    }
  }
  EXPECT_THAT(violations, ::testing::IsEmpty());
}

// The check itself: an RL-kit file that includes the navigation stack is
// named, with its line.
TEST(LayeringCheck, NamesAnIncludeThatClimbs) {
  const fs::path root = fs::temp_directory_path() /
                        ("volohm_layering_" + std::to_string(::getpid()));
  fs::create_directories(root / "learning");
  fs::create_directories(root / "navigation");
  std::ofstream(root / "learning/bad.cc")
      << "#include \"core/rng.h\"\n#include \"navigation/nav_world.h\"\n";
  std::ofstream(root / "navigation/good.cc")
      << "#include \"learning/agent.h\"\n";
  const std::vector<std::string> found = ClimbingIncludes(root);
  fs::remove_all(root);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_THAT(found[0],
              ::testing::HasSubstr(
                  "learning/bad.cc:2 includes navigation/nav_world.h"));
}

}  // namespace
}  // namespace volohm
