#include "navigation/navigation_summary.h"

#include <cmath>
#include <sstream>

#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "navigation/change_attribution.h"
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

// "+6.0 s": a time on the run's one clock, from the true change.
std::string FromChange(double t, double change_time) {
  if (!std::isfinite(change_time)) return Number(t, 1) + " s";
  const double d = t - change_time;
  return (d >= 0 ? "+" : "") + Number(d, 1) + " s";
}

// The timeline of one controller's Om events, each with its verdict.
void WriteTimeline(const NavScenario& s, const NavControllerResult& c,
                   std::ostream& out) {
  const double t0 = c.change_time;
  if (!std::isfinite(t0)) {
    out << "  the world never changed in this run\n";
  } else {
    out << "  the world changes at t=" << Number(t0, 1) << " s";
    for (const NavEvent& e : s.events) {
      out << " (" << NavEventKindName(e.kind) << " " << CellList(e.cells)
          << ")";
    }
    out << "; times count from it\n";
  }
  std::vector<const NavEventRecord*> before;
  for (const NavEventRecord& e : c.events) {
    if (e.verdict == kFalseAlarm && !std::isfinite(e.true_time)) {
      before.push_back(&e);
    }
  }
  if (!before.empty()) {
    constexpr size_t kShown = 3;
    out << "  " << before.size() << " false alarm"
        << (before.size() == 1 ? "" : "s") << " in the static world:";
    for (size_t i = 0; i < before.size() && i < kShown; ++i) {
      out << (i == 0 ? " " : ", ")
          << "t=" << FromChange(before[i]->detected_time, t0) << " "
          << CellList(before[i]->cells, 3);
    }
    if (before.size() > kShown)
      out << ", and " << before.size() - kShown << " more";
    out << "\n";
  }
  for (const NavEventRecord& e : c.events) {
    if (!std::isfinite(e.true_time) || e.verdict == kRepeat) continue;
    out << "  t=" << FromChange(e.detected_time, t0) << "  ";
    if (e.verdict == kDetection) {
      out << "detected the " << e.type << " from the " << e.source << ": "
          << CellList(e.cells) << " (latency " << Number(e.latency, 1)
          << " s)\n";
    } else {
      out << "false alarm: " << CellList(e.cells) << " (no change there)\n";
    }
  }
  const NavDetection& d = c.detection;
  if (d.repeats > 0) {
    out << "  " << d.repeats << " later event" << (d.repeats == 1 ? "" : "s")
        << " saw the change again\n";
  }
  if (d.missed() > 0) {
    out << "  missed: " << d.missed() << " of " << d.changes
        << " change(s) never detected ("
        << (d.in_range ? "the robot came within the lidar's range"
                       : "the robot never came within the lidar's range")
        << ")\n";
  }
}

// "trips from the start after the change: 3, the 2nd within the
// tolerance (10.4 m, 1.04x the optimum 10.0 m)".
void WriteTrips(const NavControllerResult& c, std::ostringstream& out) {
  out << "  trips from the start after the change: " << c.trips.size() - 1;
  const int optimal = c.optimal_trip();
  if (optimal < 0) {
    out << ", none within the tolerance\n";
    return;
  }
  const NavTripRecord& t = c.trips[optimal];
  out << ", trip " << optimal << " within the tolerance ("
      << Number(t.length, 1) << " m";
  if (t.optimum > 0) {
    out << ", " << Number(t.length / t.optimum, 2) << "x the optimum "
        << Number(t.optimum, 1) << " m";
  }
  out << ")\n";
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
    if (c.controller.learns()) {
      out << " pre-trained " << c.pre_episodes << " episodes ("
          << (c.mastered ? "mastered" : "not mastered") << ")";
    }
    out << "\n";
    WriteTimeline(s, c, out);
    if (!c.controller.learns()) {
      out << "  " << c.replans << " replan(s) after the change\n";
    }
    if (!c.recoveries.empty()) {
      out << "  recovery behaviours, the belief holding no path:";
      const char* separator = " ";
      for (const NavRecoveryRecord& r : c.recoveries) {
        const double from = std::isfinite(c.change_time) ? c.change_time : 0.0;
        out << separator << r.behaviour << " at " << Number(r.time - from, 1)
            << " s, " << (r.path_found ? "a path" : "no path");
        separator = "; ";
      }
      out << "\n";
    }
    if (c.trips.size() > 1) WriteTrips(c, out);
    out << "  " << (c.recovered ? "recovered" : "did not recover");
    if (c.recovered) {
      out << " " << Number(c.recovery_time, 1) << " s after the change";
      if (c.recovery_episodes > 0) {
        out << ", in " << c.recovery_episodes << " episodes";
      }
    }
    if (std::isfinite(c.goal_distance)) {
      out << "; drove " << Number(c.goal_distance, 1)
          << " m from the change to the goal, "
          << Number(c.goal_distance / c.goal_optimum, 2) << "x the optimum "
          << Number(c.goal_optimum, 1) << " m";
    } else if (std::isfinite(c.change_time)) {
      out << "; never reached the goal after the change";
    }
    out << "\n";
  }
  core::TextTable table({"controller", "recovered", "time s", "episodes",
                         "hazards", "collisions", "detected s", "false alarms",
                         "to goal m", "/optimum", "compute ms"});
  for (const NavControllerResult& c : r.controllers) {
    const NavDetection& d = c.detection;
    const std::string detected =
        d.changes == 0 ? "-"
                       : (d.missed() > 0 ? "missed" : Number(d.latency, 1));
    table.AddRow(
        {c.controller.name, c.recovered ? "yes" : "no",
         Number(c.recovery_time, 1),
         c.recovery_episodes > 0 ? std::to_string(c.recovery_episodes) : "-",
         std::to_string(c.hazards), std::to_string(c.collisions), detected,
         std::to_string(d.false_alarms_before) + " + " +
             std::to_string(d.false_alarms_after),
         Number(c.goal_distance, 1),
         Number(c.goal_distance / c.goal_optimum, 2), Number(c.compute_ms, 0)});
  }
  out << "\n" << table.Render();
  out << "times from the true change; false alarms before + after it; to goal: "
         "metres driven from the change to the goal, over the optimum from "
         "where the robot stood (learners: their neighbours, from the start; "
         "OMPL's planners: any-angle; grid planners, dstar: their "
         "neighbours)\n";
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

// The planner's trips after the change, times from it.
nlohmann::json TripsJson(const NavControllerResult& c) {
  nlohmann::json list = nlohmann::json::array();
  for (const NavTripRecord& t : c.trips) {
    list.push_back(
        {{"time_from_change", core::JsonNumber(t.start_time - c.change_time)},
         {"length", core::JsonNumber(t.length)},
         {"optimum", core::JsonNumber(t.optimum)},
         {"within_tolerance", t.optimal}});
  }
  return list;
}

// The recovery behaviours run, times from the change (before it, negative).
nlohmann::json RecoveriesJson(const NavControllerResult& c) {
  nlohmann::json list = nlohmann::json::array();
  for (const NavRecoveryRecord& r : c.recoveries) {
    list.push_back(
        {{"behaviour", r.behaviour},
         {"time", core::JsonNumber(r.time)},
         {"time_from_change", core::JsonNumber(r.time - c.change_time)},
         {"position", {r.position.x(), r.position.y()}},
         {"voxels_forgotten", r.voxels_forgotten},
         {"path_found", r.path_found}});
  }
  return list;
}

nlohmann::json NavigateSummaryJson(const NavResult& r) {
  const NavScenario& s = r.options.scenario;
  nlohmann::json events = nlohmann::json::array();
  nlohmann::json controllers = nlohmann::json::object();
  for (const NavControllerResult& c : r.controllers) {
    for (const NavEventRecord& e : c.events) {
      events.push_back({{"controller", c.controller.name},
                        {"verdict", e.verdict},
                        {"change", e.change >= 0 ? nlohmann::json(e.change)
                                                 : nlohmann::json()},
                        {"time_from_change",
                         core::JsonNumber(e.detected_time - c.change_time)},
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
        {"change_time", core::JsonNumber(c.change_time)},
        {"goal_distance", core::JsonNumber(c.goal_distance)},
        {"goal_optimum", core::JsonNumber(c.goal_optimum)},
        {"detection",
         {{"changes", c.detection.changes},
          {"detected", c.detection.detected},
          {"missed", c.detection.missed()},
          {"latency", core::JsonNumber(c.detection.latency)},
          {"repeats", c.detection.repeats},
          {"true_events", c.detection.true_events},
          {"false_alarms_before", c.detection.false_alarms_before},
          {"false_alarms_after", c.detection.false_alarms_after},
          {"scans_before_change", c.detection.scans_before},
          {"in_range", c.detection.in_range}}},
        {"compute_ms", c.compute_ms},
        {"profile_ms",
         {{"sensing", c.sensing_ms},
          {"mapping", c.mapping_ms},
          {"checking", c.checking_ms},
          {"planning", c.planning_ms},
          {"learning_and_rest", c.learning_ms()}}},
        {"decisions", c.decisions},
        {"replans", c.replans},
        {"recoveries", RecoveriesJson(c)},
        {"trips", TripsJson(c)},
        {"optimal_trip", c.optimal_trip() > 0 ? nlohmann::json(c.optimal_trip())
                                              : nlohmann::json()},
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
