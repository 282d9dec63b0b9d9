// volohm_bench_table BENCH.json: the Markdown table of a volohm_bench run
// (Google Benchmark's JSON output), one row per benchmark (the median of its
// repetitions when there are several), then the ratios of the pairs that
// compare two implementations measured in the same run. scripts/bench.sh puts
// it into the README.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
  std::string label;  // the benchmark's own label (a map's name, say)
  double real_ns = 0;
  double cpu_ns = 0;
  double items_per_second = NAN;
};

// What each benchmark measures, by name prefix.
const std::vector<std::pair<std::string, std::string>>& Descriptions() {
  static const std::vector<std::pair<std::string, std::string>> d = {
      {"BM_FrozenLakeStepWithQUpdate",
       "FrozenLake step + epsilon-greedy Q update"},
      {"BM_ReferenceStepWithQUpdate", "hand-inlined reference step + Q update"},
      {"BM_VecFrozenLakeStep",
       "a batch of slippery 4x4 lakes stepped together (steps of all lakes)"},
      {"BM_ReplicateTrials",
       "replicate trials, default experiment, one thread"},
      {"BM_WorldModelInsert",
       "scan insertion into the world model (with change detection)"},
      {"BM_RawOctomapInsert", "the same scan into raw OctoMap"},
      {"BM_Geb079TruthRays",
       "level rays into geb079's truth octree (bitset:1 walks its bitset)"},
      {"BM_DepthFrameInsert",
       "a drone's 64 x 48 depth frame into the world model (raw_octomap:1: "
       "into raw OctoMap with change detection)"},
      {"BM_ChangeToEvent", "change-to-event latency (box appears to Om event)"},
      {"BM_AbstractionUpdateOneBox",
       "grid abstraction: incremental update for one box"},
      {"BM_AbstractionRebuild", "grid abstraction: full rebuild"},
      {"BM_SampleEntropyActions", "SampEn of N actions (exact-match path)"},
      {"BM_SampleEntropyPairCount", "SampEn of N actions (O(N^2) pair count)"},
      {"BM_NavWorldScanWarehouse", "one 90-beam scan in the warehouse"},
      {"BM_NavWorldSubgoalMotionWarehouse",
       "one subgoal decision's motion (checks, scans)"},
      {"BM_LearnerDecisions",
       "a learner's first 100 episodes, items are decisions (flight:0 the 2D "
       "warehouse, flight:1 drone-forest)"},
      {"BM_GridAStarMovingAi", "A* query on a Moving AI map"},
      {"BM_AStarReplanMovingAi",
       "A* from scratch after a cell of the path is blocked"},
      {"BM_DStarLiteReplanMovingAi", "D* Lite's repair after the same block"},
      {"BM_FclValidityCheckGeb079",
       "FCL cylinder-vs-octree validity checks on geb079"},
      {"BM_RrtConnectReplanForest",
       "RRTConnect in R3 around a fallen trunk in a 15 m forest (ratio: its "
       "length over 26-connected A*'s)"},
      {"BM_RrtConnectReplan", "RRTConnect replanning around a new box"},
      {"BM_RemainingPathCheckGeb079", "re-check of a remaining path on geb079"},
      {"BM_DecayFit1000SyntheticTraces",
       "Ceres decay fits of 1,000 synthetic traces"},
      {"BM_AnalyzeTune1000Traces",
       "tune's whole analysis of 1,001 real traces"},
      {"BM_ResponseSurfaceFit", "one Ceres response-surface fit"},
  };
  return d;
}

// Pairs measured in the same run: (numerator, denominator, what the ratio
// says). Ratios of CPU time: below 1 means the first is faster.
struct Pair {
  const char* a;
  const char* b;
  const char* what;
};
const std::vector<Pair>& Pairs() {
  static const std::vector<Pair> p = {
      {"BM_FrozenLakeStepWithQUpdate/slippery:0", "BM_ReferenceStepWithQUpdate",
       "volohm's step + update against the hand-inlined loop (time)"},
      {"BM_WorldModelInsert", "BM_RawOctomapInsert/change_detection:1",
       "world model against raw OctoMap with change detection (time)"},
      {"BM_DepthFrameInsert/raw_octomap:0", "BM_DepthFrameInsert/raw_octomap:1",
       "a depth frame into the world model against raw OctoMap with change "
       "detection (time)"},
      {"BM_Geb079TruthRays/bitset:1", "BM_Geb079TruthRays/bitset:0",
       "castRay's walk over the occupied-voxel bitset against OctoMap's "
       "(time)"},
      {"BM_AbstractionUpdateOneBox/side_m:80",
       "BM_AbstractionRebuild/side_m:80",
       "incremental abstraction update against a rebuild, 80 m (time)"},
      {"BM_LearnerDecisions/flight:1/iterations:100",
       "BM_LearnerDecisions/flight:0/iterations:100",
       "a learner's 100 episodes in drone-forest against the 2D warehouse "
       "(time; the decisions differ, see items/s)"},
      {"BM_SampleEntropyActions/1000", "BM_SampleEntropyPairCount/1000",
       "SampEn exact-match path against the pair count, N = 1000 (time)"},
  };
  return p;
}

std::string Describe(const std::string& name) {
  for (const auto& [prefix, text] : Descriptions()) {
    if (name.rfind(prefix, 0) == 0) return text;
  }
  return "";
}

std::string Time(double ns) {
  char buffer[64];
  if (ns >= 1e9) {
    std::snprintf(buffer, sizeof buffer, "%.2f s", ns / 1e9);
  } else if (ns >= 1e6) {
    std::snprintf(buffer, sizeof buffer, "%.2f ms", ns / 1e6);
  } else if (ns >= 1e3) {
    std::snprintf(buffer, sizeof buffer, "%.2f µs", ns / 1e3);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1f ns", ns);
  }
  return buffer;
}

std::string Rate(double per_second) {
  if (!std::isfinite(per_second)) return "";
  char buffer[64];
  if (per_second >= 1e6) {
    std::snprintf(buffer, sizeof buffer, "%.1f M/s", per_second / 1e6);
  } else if (per_second >= 1e3) {
    std::snprintf(buffer, sizeof buffer, "%.1f k/s", per_second / 1e3);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1f /s", per_second);
  }
  return buffer;
}

double ToNs(double value, const std::string& unit) {
  if (unit == "us") return value * 1e3;
  if (unit == "ms") return value * 1e6;
  if (unit == "s") return value * 1e9;
  return value;
}

// D* Lite's repair against A* from scratch, per map (rows) and where the
// block lies on the path (columns), from the pairs measured in this run.
void ReplanTable(std::map<std::string, Row>& rows) {
  const std::string dstar = "BM_DStarLiteReplanMovingAi/",
                    astar = "BM_AStarReplanMovingAi/";
  std::map<std::string, std::map<std::string, std::string>> cells;
  std::vector<std::string> maps;
  for (const auto& [name, row] : rows) {
    if (name.rfind(dstar, 0) != 0) continue;
    const std::string args = name.substr(dstar.size());
    if (!rows.count(astar + args)) continue;
    const size_t comma = row.label.find(", ");
    if (comma == std::string::npos) continue;
    const std::string map = row.label.substr(0, comma),
                      at = row.label.substr(comma + 2);
    if (!cells.count(map)) maps.push_back(map);
    const double a = rows[astar + args].cpu_ns, d = row.cpu_ns;
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%s / %s (%.1fx %s)", Time(a).c_str(),
                  Time(d).c_str(), d < a ? a / d : d / a,
                  d < a ? "faster" : "slower");
    cells[map][at] = buffer;
  }
  if (maps.empty()) return;
  std::cout << "\n| replan after one cell of the path is blocked: A* from "
               "scratch / D* Lite (D* Lite's speed), same run | near the robot "
               "(10%) | halfway | near the goal (90%) |\n|---|---|---|---|\n";
  for (const std::string& map : maps) {
    std::cout << "| " << map << " | " << cells[map]["near"] << " | "
              << cells[map]["mid"] << " | " << cells[map]["far"] << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: volohm_bench_table BENCH.json\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  // Google Benchmark writes a counter that is not a number as a bare NaN or
  // inf, which JSON has no words for.
  const std::string json = std::regex_replace(
      text.str(), std::regex(R"(:\s*-?(nan|NaN|inf|Infinity)\b)"), ": null");
  const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.contains("benchmarks")) {
    std::cerr << argv[1] << ": not Google Benchmark JSON output\n";
    return 2;
  }
  std::vector<std::string> order;
  std::map<std::string, Row> rows;
  for (const auto& b : j["benchmarks"]) {
    const std::string run = b.value("run_name", b.value("name", ""));
    const std::string aggregate = b.value("aggregate_name", "");
    if (!aggregate.empty() && aggregate != "median") continue;
    if (!rows.count(run)) order.push_back(run);
    Row& r = rows[run];
    const std::string unit = b.value("time_unit", "ns");
    r.real_ns = ToNs(b.value("real_time", 0.0), unit);
    r.cpu_ns = ToNs(b.value("cpu_time", 0.0), unit);
    if (b.contains("label")) r.label = b["label"].get<std::string>();
    if (b.contains("items_per_second") && b["items_per_second"].is_number()) {
      r.items_per_second = b["items_per_second"].get<double>();
    }
  }
  std::cout << "| benchmark | what it measures | wall time per iteration | CPU "
               "time per iteration | items |\n"
               "|---|---|---|---|---|\n";
  for (const std::string& name : order) {
    const Row& r = rows[name];
    std::cout << "| `" << name << "` | " << Describe(name)
              << (r.label.empty() ? "" : " (" + r.label + ")") << " | "
              << Time(r.real_ns) << " | " << Time(r.cpu_ns) << " | "
              << Rate(r.items_per_second) << " |\n";
  }
  std::cout << "\n| ratio, same run | value |\n|---|---|\n";
  for (const Pair& p : Pairs()) {
    if (!rows.count(p.a) || !rows.count(p.b)) continue;
    const double ratio = rows[p.a].cpu_ns / rows[p.b].cpu_ns;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3g (%.1fx %s)", ratio,
                  ratio < 1 ? 1 / ratio : ratio,
                  ratio < 1 ? "faster" : "slower");
    std::cout << "| " << p.what << " | " << buffer << " |\n";
  }
  ReplanTable(rows);
  return 0;
}
