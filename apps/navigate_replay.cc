#include "apps/navigate_replay.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "apps/replay/replay_html.h"
#include "core/atomic_file.h"
#include "core/check.h"

namespace volohm::apps {
namespace {

using navigation::NavControllerResult;
using navigation::NavEvent;
using navigation::NavResult;

// Millimetres and milliseconds are plenty for a picture, and keep the file
// small; NaN (no value) is null.
nlohmann::json Rounded(double value) {
  if (!std::isfinite(value)) return nullptr;
  return std::round(value * 1000) / 1000;
}

nlohmann::json CellJson(core::Cell cell) { return {cell.row, cell.col}; }

nlohmann::json PointsJson(const std::vector<Eigen::Vector2d>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector2d& p : points) {
    out.push_back({Rounded(p.x()), Rounded(p.y())});
  }
  return out;
}

// A grid's cells (Grid, Grid3), 1 where non-zero, in its flat order.
template <typename Grid>
nlohmann::json FlatGrid(const Grid& grid) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < grid.size(); ++i) out.push_back(grid[i] ? 1 : 0);
  return out;
}

// The events' kinds, each once, in their order: "block, move_goal".
template <typename Event, typename KindName>
std::string EventKinds(const std::vector<Event>& events, KindName name) {
  std::string kinds;
  for (const Event& e : events) {
    const std::string kind = name(e.kind);
    if (kinds.find(kind) == std::string::npos) {
      kinds += (kinds.empty() ? "" : ", ") + kind;
    }
  }
  return kinds;
}

int BeliefCode(mapping::CellState state) {
  switch (state) {
    case mapping::CellState::kFree:
      return 1;
    case mapping::CellState::kBlocked:
      return 2;
    default:
      return 0;
  }
}

// Flight: cubes are [layer, row, col], flat indices layer-major, as Grid3's.
nlohmann::json CubeJson(core::Cell3 c) { return {c.layer, c.row, c.col}; }

nlohmann::json PointJson(const Eigen::Vector3d& p) {
  return {Rounded(p.x()), Rounded(p.y()), Rounded(p.z())};
}

nlohmann::json PointsJson(const std::vector<Eigen::Vector3d>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) out.push_back(PointJson(p));
  return out;
}

// Columns rather than rows of objects: a learner drives tens of thousands
// of subgoals. Positions are 2D on the ground, 3D in flight.
template <typename Point>
nlohmann::json TrajectoryJson(const std::vector<Point>& points) {
  constexpr bool kFlight = decltype(Point::position)::RowsAtCompileTime == 3;
  nlohmann::json out = {{"t", nlohmann::json::array()},
                        {"x", nlohmann::json::array()},
                        {"y", nlohmann::json::array()},
                        {"e", nlohmann::json::array()}};
  if (kFlight) out["z"] = nlohmann::json::array();
  for (const Point& p : points) {
    out["t"].push_back(Rounded(p.time));
    out["x"].push_back(Rounded(p.position.x()));
    out["y"].push_back(Rounded(p.position.y()));
    if constexpr (kFlight) out["z"].push_back(Rounded(p.position.z()));
    out["e"].push_back(p.episode);
  }
  return out;
}

nlohmann::json EpisodesJson(
    const std::vector<navigation::NavEpisodeRecord>& records) {
  nlohmann::json out = {{"t", nlohmann::json::array()},
                        {"eps", nlohmann::json::array()},
                        {"post", nlohmann::json::array()}};
  for (const navigation::NavEpisodeRecord& e : records) {
    out["t"].push_back(Rounded(e.sim_time));
    out["eps"].push_back(Rounded(e.epsilon));
    out["post"].push_back(e.post_event ? 1 : 0);
  }
  return out;
}

// The belief's log of cell (or cube) changes; `index` flattens a cell as
// the page does.
template <typename Change, typename Index>
nlohmann::json BeliefJson(const std::vector<Change>& changes, Index index) {
  nlohmann::json out = {{"t", nlohmann::json::array()},
                        {"i", nlohmann::json::array()},
                        {"s", nlohmann::json::array()}};
  for (const Change& b : changes) {
    out["t"].push_back(Rounded(b.time));
    out["i"].push_back(index(b));
    out["s"].push_back(BeliefCode(b.state));
  }
  return out;
}

// What every controller's entry holds, ground or flight.
template <typename Result>
nlohmann::json ControllerJson(const Result& c, nlohmann::json belief,
                              nlohmann::json events) {
  return {{"name", c.controller.name},
          {"change_time", Rounded(c.change_time)},
          {"recovered", c.recovered},
          {"recovery_time", Rounded(c.recovery_time)},
          {"trajectory", TrajectoryJson(c.trajectory)},
          {"episodes", EpisodesJson(c.episodes)},
          {"belief", std::move(belief)},
          {"events", std::move(events)},
          {"route_before", PointsJson(c.route_before)},
          {"route_after", PointsJson(c.route_after)}};
}

nlohmann::json ControllerJson(const NavControllerResult& c, int cols) {
  nlohmann::json events = nlohmann::json::array();
  for (const navigation::NavEventRecord& e : c.events) {
    nlohmann::json cells = nlohmann::json::array();
    for (const core::Cell& cell : e.cells) cells.push_back(CellJson(cell));
    events.push_back({{"type", e.type},
                      {"detected_time", Rounded(e.detected_time)},
                      {"latency", Rounded(e.latency)},
                      {"cells", cells}});
  }
  const auto index = [cols](const navigation::BeliefCellChange& b) {
    return b.cell.row * cols + b.cell.col;
  };
  return ControllerJson(c, BeliefJson(c.belief_changes, index),
                        std::move(events));
}

nlohmann::json ReplayJson(const NavResult& r) {
  const navigation::NavScenario& s = r.options.scenario;
  nlohmann::json event_cells = nlohmann::json::array();
  nlohmann::json goal_after = nullptr;
  for (const NavEvent& e : s.events) {
    if (e.kind == NavEvent::Kind::kMoveGoal) {
      goal_after = CellJson(e.cells.front());
      continue;
    }
    for (const core::Cell& cell : e.cells)
      event_cells.push_back(CellJson(cell));
  }
  nlohmann::json controllers = nlohmann::json::array();
  for (const NavControllerResult& c : r.controllers) {
    controllers.push_back(ControllerJson(c, s.cols));
  }
  return {{"scenario",
           {{"name", s.name},
            {"description", s.description},
            {"rows", s.rows},
            {"cols", s.cols},
            {"cell_size", s.cell_size},
            {"origin", {s.origin.x(), s.origin.y()}},
            {"robot_radius", s.robot_radius},
            {"start", CellJson(s.start)},
            {"goal", CellJson(s.goal)}}},
          {"seed", r.options.seed},
          {"truth_before", FlatGrid(r.truth_before)},
          {"truth_after", FlatGrid(r.truth_after)},
          {"event_cells", event_cells},
          {"event_kinds", EventKinds(s.events, navigation::NavEventKindName)},
          {"goal_after", goal_after},
          {"controllers", controllers}};
}

// `cubes` flattens a cube as the page does (Grid3's order).
nlohmann::json ControllerJson(const navigation::FlightControllerResult& c,
                              const core::Grid3<uint8_t>& cubes) {
  nlohmann::json events = nlohmann::json::array();
  for (const navigation::FlightEventRecord& e : c.events) {
    nlohmann::json cubes = nlohmann::json::array();
    for (const core::Cell3& cube : e.cells) cubes.push_back(CubeJson(cube));
    events.push_back(
        {{"type", e.detection ? "detection" : "false alarm"},
         {"detected_time", Rounded(e.time)},
         {"latency", e.detection ? Rounded(e.time - c.change_time) : nullptr},
         {"cells", cubes}});
  }
  const auto index = [&cubes](const navigation::BeliefCubeChange& b) {
    return cubes.Index(b.cube);
  };
  return ControllerJson(c, BeliefJson(c.belief_changes, index),
                        std::move(events));
}

nlohmann::json ReplayJson(const navigation::FlightResult& r) {
  const navigation::FlightScenario& s = r.options.scenario;
  // The cubes the change turned, and where the goal went.
  nlohmann::json event_cells = nlohmann::json::array();
  for (int i = 0; i < r.truth_before.size(); ++i) {
    if (r.truth_before[i] != r.truth_after[i]) {
      event_cells.push_back(CubeJson(r.truth_before.CellOf(i)));
    }
  }
  nlohmann::json goal_after = nullptr;
  for (const navigation::FlightEvent& e : s.events) {
    if (e.kind == navigation::FlightEvent::Kind::kMoveGoal) {
      goal_after = CubeJson(e.goal);
    }
  }
  nlohmann::json controllers = nlohmann::json::array();
  for (const navigation::FlightControllerResult& c : r.controllers) {
    controllers.push_back(ControllerJson(c, r.truth_before));
  }
  const Eigen::Vector3d& o = s.frame.origin;
  return {
      {"scenario",
       {{"flight", true},
        {"name", s.name},
        {"description", s.description},
        {"layers", s.frame.layers},
        {"rows", s.frame.rows},
        {"cols", s.frame.cols},
        {"cell_size", s.frame.cell_size},
        {"origin", {o.x(), o.y(), o.z()}},
        {"robot_radius", s.drone_radius},
        {"start", CubeJson(s.start)},
        {"goal", CubeJson(s.goal)},
        {"start_point", PointJson(r.start_point)}}},
      {"seed", r.options.settings.seed},
      {"truth_before", FlatGrid(r.truth_before)},
      {"truth_after", FlatGrid(r.truth_after)},
      {"event_cells", event_cells},
      {"event_kinds", EventKinds(s.events, navigation::FlightEventKindName)},
      {"goal_after", goal_after},
      {"controllers", controllers}};
}

// The page with `data` in its data block.
std::string EmbedInPage(const nlohmann::json& data) {
  // Text that is not UTF-8 shows as U+FFFD rather than stop the run. Every
  // '<' (in JSON, only ever inside a string) becomes \u003c, the same JSON,
  // so that no "</script>" or "<!--" can end or bend the data's block.
  const std::string dumped =
      data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string json;
  json.reserve(dumped.size());
  for (const char c : dumped) {
    if (c == '<') {
      json += "\\u003c";
    } else {
      json += c;
    }
  }
  std::string page = ReplayHtmlTemplate();
  const std::string placeholder = "/*VOLOHM_REPLAY_DATA*/";
  const size_t at = page.find(placeholder);
  VOLOHM_DEMAND(at != std::string::npos);
  return page.replace(at, placeholder.size(), json);
}

}  // namespace

std::string FormatReplay(const NavResult& result) {
  return EmbedInPage(ReplayJson(result));
}

void WriteReplay(const std::string& path, const NavResult& result) {
  core::WriteFileAtomically(path, FormatReplay(result));
}

std::string FormatReplay(const navigation::FlightResult& result) {
  return EmbedInPage(ReplayJson(result));
}

void WriteReplay(const std::string& path,
                 const navigation::FlightResult& result) {
  core::WriteFileAtomically(path, FormatReplay(result));
}

}  // namespace volohm::apps
