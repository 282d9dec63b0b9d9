#include "experiments/compare/movingai_suite.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/check.h"
#include "core/rng.h"
#include "mapping/movingai.h"
#include "planning/grid_astar.h"

namespace volohm::compare {
namespace {

// More than half of a cell's map cells blocked makes it an obstacle.
core::Grid<uint8_t> Abstract(const core::Grid<uint8_t>& map, int k) {
  const int rows = (map.rows() + k - 1) / k, cols = (map.cols() + k - 1) / k;
  core::Grid<uint8_t> cells(rows, cols, 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      int blocked = 0, total = 0;
      for (int y = r * k; y < std::min(map.rows(), (r + 1) * k); ++y) {
        for (int x = c * k; x < std::min(map.cols(), (c + 1) * k); ++x) {
          blocked += map.at({y, x}) != 0;
          ++total;
        }
      }
      cells.at({r, c}) = 2 * blocked > total;
    }
  }
  return cells;
}

std::vector<std::string> Rows(const core::Grid<uint8_t>& cells) {
  std::vector<std::string> rows(cells.rows(), std::string(cells.cols(), '.'));
  for (int i = 0; i < cells.size(); ++i) {
    const core::Cell c = cells.CellOf(i);
    if (cells[i]) rows[c.row][c.col] = '#';
  }
  return rows;
}

planning::GridPathResult Route(const core::Grid<uint8_t>& cells, core::Cell a,
                               core::Cell b) {
  return planning::GridAStar(cells, a, b, planning::Connectivity::kFour);
}

}  // namespace

void MovingAiSuiteOptions::Validate() const {
  VOLOHM_THROW_UNLESS(!map.empty() && !scen.empty(),
                      "the movingai suite needs --map FILE and --scen FILE");
  VOLOHM_THROW_UNLESS(problems >= 1,
                      "--problems " << problems << ": expected >= 1");
  VOLOHM_THROW_UNLESS(cell_size >= 1,
                      "--coarsen " << cell_size << ": expected >= 1");
  VOLOHM_THROW_UNLESS(
      change_at == "near" || change_at == "mid" || change_at == "far" ||
          change_at == "all",
      "--change-at " << change_at << ": expected near, mid, far or all");
}

std::vector<SuiteScenario> MovingAiScenarios(const MovingAiSuiteOptions& o) {
  o.Validate();
  const mapping::MovingAiMap map = mapping::LoadMovingAiMap(o.map);
  const std::vector<mapping::ScenarioProblem> problems =
      mapping::LoadMovingAiScenario(o.scen);
  mapping::CheckScenarioAgainstMap(problems, map, o.scen);
  const core::Grid<uint8_t> cells = Abstract(map.Blocked(), o.cell_size);
  const std::string stem = std::filesystem::path(o.map).stem().string();
  std::vector<SuiteScenario> scenarios;
  const size_t n = problems.size();
  // Candidates in an even spread over the file, then the rest in order.
  std::vector<size_t> order;
  const size_t want = std::min(n, static_cast<size_t>(o.problems));
  for (size_t k = 0; k < want; ++k) order.push_back(k * n / want);
  for (size_t i = 0; i < n; ++i) {
    if (std::find(order.begin(), order.end(), i) == order.end()) {
      order.push_back(i);
    }
  }
  const std::vector<std::string> strata =
      o.change_at == "all" ? std::vector<std::string>{"near", "mid", "far"}
                           : std::vector<std::string>{o.change_at};
  const double route_fraction = navigation::NavScenario{}.timing.route_fraction;
  int chosen = 0;
  for (size_t i : order) {
    if (chosen >= o.problems) break;
    const mapping::ScenarioProblem& p = problems[i];
    const core::Cell start{p.start_y / o.cell_size, p.start_x / o.cell_size};
    const core::Cell goal{p.goal_y / o.cell_size, p.goal_x / o.cell_size};
    if (cells.at(start) || cells.at(goal) || start == goal) continue;
    const planning::GridPathResult route = Route(cells, start, goal);
    if (!route.found) continue;
    // The route ahead of where the planners stand at the change (its
    // route_fraction), two cells kept clear at either end, in thirds.
    const size_t n = route.path.size();
    const size_t first =
        2 + static_cast<size_t>(std::ceil(route_fraction * (n - 1)));
    if (n < first + 2 + 3) continue;
    const size_t m = n - 2 - first;
    const std::string name = stem + ":" + std::to_string(p.line);
    std::vector<SuiteScenario> problem_scenarios;
    for (const std::string& stratum : strata) {
      // A seeded cell of the stratum's third of the route whose blocking
      // keeps the goal reachable.
      const size_t third = stratum == "near" ? 0 : stratum == "mid" ? 1 : 2;
      std::vector<core::Cell> candidates(
          route.path.begin() + first + third * m / 3,
          route.path.begin() + first + (third + 1) * m / 3);
      core::Rng rng(
          core::DeriveSeed(o.seed, "movingai", stem + ":" + stratum, p.line));
      for (size_t k = candidates.size(); k > 1; --k) {
        std::swap(candidates[k - 1],
                  candidates[rng.UniformInt(static_cast<uint32_t>(k))]);
      }
      for (const core::Cell& block : candidates) {
        core::Grid<uint8_t> changed = cells;
        changed.at(block) = 1;
        const planning::GridPathResult detour = Route(changed, start, goal);
        if (!detour.found) continue;
        const std::string id = strata.size() > 1 ? name + ":" + stratum : name;
        navigation::NavScenario s = navigation::GridNavScenario(
            id,
            "Moving AI " + stem + ", scenario line " + std::to_string(p.line) +
                ", in cells of " + std::to_string(o.cell_size) +
                " map cells; an obstacle on the A* route, " +
                (stratum == "near"  ? "near the start"
                 : stratum == "mid" ? "halfway"
                                    : "near the goal"),
            Rows(cells), start, goal,
            {navigation::NavEvent{
                navigation::NavEvent::Kind::kBlock, {block}, 0}});
        // Room for the detour several times over.
        s.max_steps =
            std::max(s.max_steps, 4 * static_cast<int>(detour.length));
        problem_scenarios.push_back(
            {"movingai:" + id, s, stratum, std::nullopt});
        break;
      }
    }
    // Every stratum or none, so that the strata hold the same problems.
    if (problem_scenarios.size() < strata.size()) continue;
    scenarios.insert(scenarios.end(), problem_scenarios.begin(),
                     problem_scenarios.end());
    ++chosen;
  }
  VOLOHM_THROW_UNLESS(!scenarios.empty(),
                      o.scen << ": no problem of " << o.map
                             << " gives a blockable route at --coarsen "
                             << o.cell_size);
  return scenarios;
}

}  // namespace volohm::compare
