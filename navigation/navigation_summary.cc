#include "navigation/navigation_summary.h"

#include <cmath>
#include <sstream>

#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "navigation/navigation_config.h"

namespace volohm::navigation {
namespace {

std::string Number(double value, int decimals) {
  return std::isfinite(value) ? core::Fixed(value, decimals) : "-";
}

nlohmann::json CellsJson(const std::vector<core::Cell>& cells) {
  nlohmann::json out = nlohmann::json::array();
  for (const core::Cell& c : cells) out.push_back({c.row, c.col});
  return out;
}

nlohmann::json PathJson(const std::vector<Eigen::Vector2d>& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector2d& p : path) out.push_back({p.x(), p.y()});
  return out;
}

}  // namespace

std::string FormatNavigateReport(const NavResult& r) {
  const NavScenario& s = r.options.scenario;
  std::ostringstream out;
  out << "volohm navigate " << s.name << ": " << s.rows << " x " << s.cols
      << " cells of " << s.cell_size << " m, seed " << r.options.seed
      << "; shortest route " << Number(r.optimal_before, 2) << " m, after the "
      << "event " << Number(r.optimal_after, 2) << " m\n\n";
  for (const NavControllerResult& c : r.controllers) {
    out << c.controller.name << ":";
    if (c.controller.kind != NavControllerKind::kPlanner) {
      out << " pre-trained " << c.pre_episodes << " episodes ("
          << (c.mastered ? "mastered" : "not mastered") << ");";
    }
    out << "\n";
    int false_alarms = 0;
    for (const NavEventRecord& e : c.events) {
      if (e.type == "false_alarm") {
        ++false_alarms;
        continue;
      }
      out << "  t=" << Number(e.true_time, 1) << " s  world changes (" << e.type
          << "); detected t=" << Number(e.detected_time, 1) << " s from the "
          << e.source << " (latency " << Number(e.latency, 1) << " s, "
          << e.cells.size() << " cell" << (e.cells.size() == 1 ? "" : "s")
          << ")\n";
    }
    if (false_alarms > 0) {
      out << "  " << false_alarms
          << " Om event(s) before the change, while the map was being "
             "learned\n";
    }
    if (c.controller.kind == NavControllerKind::kPlanner) {
      out << "  " << c.replans << " replan(s) after the change\n";
    }
    out << "  " << (c.recovered ? "recovered" : "did not recover");
    if (c.recovered) {
      out << " " << Number(c.recovery_time, 1) << " s after the change";
      if (c.recovery_episodes > 0) {
        out << ", in " << c.recovery_episodes << " episodes";
      }
    }
    out << "\n";
  }
  core::TextTable table({"controller", "recovered", "time s", "episodes",
                         "hazards", "collisions", "path m", "optimum m",
                         "compute ms"});
  for (const NavControllerResult& c : r.controllers) {
    table.AddRow(
        {c.controller.name, c.recovered ? "yes" : "no",
         Number(c.recovery_time, 1),
         c.recovery_episodes > 0 ? std::to_string(c.recovery_episodes) : "-",
         std::to_string(c.hazards), std::to_string(c.collisions),
         Number(c.path_length, 2), Number(c.optimal_length, 2),
         Number(c.compute_ms, 0)});
  }
  out << "\n" << table.Render();
  core::TextTable profile({"controller", "decisions", "decisions/s", "sensing",
                           "mapping", "checking", "planning",
                           "learning + rest"});
  for (const NavControllerResult& c : r.controllers) {
    const auto share = [&](double ms) {
      return c.compute_ms > 0 ? Number(100 * ms / c.compute_ms, 0) + "%" : "-";
    };
    profile.AddRow(
        {c.controller.name, std::to_string(c.decisions),
         Number(c.compute_ms > 0 ? 1000 * c.decisions / c.compute_ms : NAN, 0),
         share(c.sensing_ms), share(c.mapping_ms), share(c.checking_ms),
         share(c.planning_ms), share(c.learning_ms())});
  }
  out << "\nwhere the compute time went (wall clock)\n" << profile.Render();
  return out.str();
}

nlohmann::json NavigateSummaryJson(const NavResult& r) {
  const NavScenario& s = r.options.scenario;
  nlohmann::json events = nlohmann::json::array();
  nlohmann::json controllers = nlohmann::json::object();
  for (const NavControllerResult& c : r.controllers) {
    for (const NavEventRecord& e : c.events) {
      events.push_back({{"controller", c.controller.name},
                        {"type", e.type},
                        {"source", e.source},
                        {"true_time", core::JsonNumber(e.true_time)},
                        {"detected_time", core::JsonNumber(e.detected_time)},
                        {"latency", core::JsonNumber(e.latency)},
                        {"cells", CellsJson(e.cells)}});
    }
    controllers[c.controller.name] = {
        {"rule", c.controller.rule},
        {"mastered", c.mastered},
        {"pre_episodes", c.pre_episodes},
        {"recovered", c.recovered},
        {"recovery_time", core::JsonNumber(c.recovery_time)},
        {"recovery_episodes", c.recovery_episodes > 0
                                  ? nlohmann::json(c.recovery_episodes)
                                  : nlohmann::json()},
        {"hazards", c.hazards},
        {"collisions", c.collisions},
        {"path_length", core::JsonNumber(c.path_length)},
        {"optimal_length", core::JsonNumber(c.optimal_length)},
        {"compute_ms", c.compute_ms},
        {"profile_ms",
         {{"sensing", c.sensing_ms},
          {"mapping", c.mapping_ms},
          {"checking", c.checking_ms},
          {"planning", c.planning_ms},
          {"learning_and_rest", c.learning_ms()}}},
        {"decisions", c.decisions},
        {"replans", c.replans},
        {"route_before", PathJson(c.route_before)},
        {"route_after", PathJson(c.route_after)}};
  }
  nlohmann::json scenario_events = nlohmann::json::array();
  for (const NavEvent& e : s.events) {
    scenario_events.push_back(
        {{"type", NavEventKindName(e.kind)}, {"cells", CellsJson(e.cells)}});
  }
  return {{"command", "navigate"},
          {"schema", core::kOutputSchema},
          {"version", core::Version()},
          {"config", NavConfigToJson(r.options)},
          {"scenario",
           {{"name", s.name},
            {"spec", s.spec},
            {"episodes", r.options.EpisodeBudget()},
            {"events", scenario_events}}},
          {"optimal_before", core::JsonNumber(r.optimal_before)},
          {"optimal_after", core::JsonNumber(r.optimal_after)},
          {"events", events},
          {"controllers", controllers}};
}

}  // namespace volohm::navigation
