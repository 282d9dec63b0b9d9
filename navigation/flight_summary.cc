#include "navigation/flight_summary.h"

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

nlohmann::json PathJson(const std::vector<Eigen::Vector3d>& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector3d& p : path) out.push_back({p.x(), p.y(), p.z()});
  return out;
}

nlohmann::json CubesJson(const std::vector<core::Cell3>& cells) {
  nlohmann::json out = nlohmann::json::array();
  for (const core::Cell3& c : cells) {
    out.push_back({c.layer, c.row, c.col});
  }
  return out;
}

std::string Subgoals(int n) { return n >= 0 ? std::to_string(n) : "-"; }

}  // namespace

std::string FormatFlightReport(const FlightResult& r) {
  const FlightScenario& s = r.options.scenario;
  const mapping::CellFrame3d& f = s.frame;
  std::ostringstream out;
  out << "volohm navigate " << s.name << " (flight): " << f.layers << " x "
      << f.rows << " x " << f.cols << " cubes of " << f.cell_size << " m, seed "
      << r.options.settings.seed << "; shortest flight "
      << Number(r.optimal_before, 2) << " m (" << Subgoals(r.subgoals_before)
      << " subgoals), after the change " << Number(r.optimal_after, 2) << " m ("
      << Subgoals(r.subgoals_after) << " subgoals)\n\n";
  for (const FlightControllerResult& c : r.controllers) {
    out << c.controller.name << ":";
    if (c.controller.learns()) {
      out << " pre-trained " << c.pre_episodes << " episodes ("
          << (c.mastered ? "mastered" : "not mastered") << ")";
    }
    out << "\n";
    if (!std::isfinite(c.change_time)) {
      out << "  the volume never changed in this run\n";
    } else {
      out << "  the volume changes at t=" << Number(c.change_time, 1) << " s; "
          << c.detections << " Om event(s) saw the change";
      if (c.detections > 0) {
        out << ", the first after " << Number(c.detection_latency, 1) << " s";
      }
      out << "; false alarms " << c.false_alarms_before << " before, "
          << c.false_alarms_after << " after\n";
    }
    if (!c.controller.learns()) {
      out << "  " << c.replans << " replan(s) and " << c.trips
          << " trip(s) after the change\n";
    }
    out << "  " << (c.recovered ? "recovered" : "did not recover");
    if (c.recovered) {
      out << " " << Number(c.recovery_time, 1) << " s after the change";
      if (c.recovery_episodes > 0) {
        out << ", in " << c.recovery_episodes << " episodes";
      }
    }
    if (std::isfinite(c.path_length)) {
      out << "; route " << Number(c.path_length, 1) << " m, "
          << Number(c.path_length / c.optimal_length, 2) << "x the optimum "
          << Number(c.optimal_length, 1) << " m";
    }
    out << "\n";
  }
  core::TextTable table({"controller", "recovered", "time s", "episodes",
                         "hazards", "collisions", "detected s", "false alarms",
                         "route m", "/optimum", "compute ms"});
  for (const FlightControllerResult& c : r.controllers) {
    table.AddRow(
        {c.controller.name, c.recovered ? "yes" : "no",
         Number(c.recovery_time, 1),
         c.recovery_episodes > 0 ? std::to_string(c.recovery_episodes) : "-",
         std::to_string(c.hazards), std::to_string(c.collisions),
         c.detections > 0 ? Number(c.detection_latency, 1) : "missed",
         std::to_string(c.false_alarms_before) + " + " +
             std::to_string(c.false_alarms_after),
         Number(c.path_length, 1), Number(c.path_length / c.optimal_length, 2),
         Number(c.compute_ms, 0)});
  }
  out << "\n" << table.Render();
  out << "times from the true change; false alarms before + after it; route: "
         "the learners' greedy route from the start, the planner's trip that "
         "recovered (or its last), over the truth's shortest flight from where "
         "it began (26-connected A* over 0.2 m cubes)\n";
  core::TextTable profile({"controller", "decisions", "decisions/s", "sensing",
                           "mapping", "checking", "planning",
                           "learning + rest"});
  for (const FlightControllerResult& c : r.controllers) {
    const auto share = [&](double ms) {
      return c.compute_ms > 0 ? Number(100 * ms / c.compute_ms, 0) + "%" : "-";
    };
    const double rest = c.compute_ms - c.sensing_ms - c.mapping_ms -
                        c.checking_ms - c.planning_ms;
    profile.AddRow(
        {c.controller.name, std::to_string(c.decisions),
         Number(c.compute_ms > 0 ? 1000 * c.decisions / c.compute_ms : NAN, 0),
         share(c.sensing_ms), share(c.mapping_ms), share(c.checking_ms),
         share(c.planning_ms), share(rest)});
  }
  out << "\nwhere the compute time went (wall clock)\n" << profile.Render();
  return out.str();
}

nlohmann::json FlightSummaryJson(const FlightResult& r) {
  const FlightScenario& s = r.options.scenario;
  nlohmann::json controllers = nlohmann::json::object();
  for (const FlightControllerResult& c : r.controllers) {
    nlohmann::json events = nlohmann::json::array();
    for (const FlightEventRecord& e : c.events) {
      events.push_back(
          {{"time", e.time},
           {"time_from_change", core::JsonNumber(e.time - c.change_time)},
           {"verdict", e.detection ? "detection" : "false_alarm"},
           {"cubes", CubesJson(e.cells)},
           {"turned_blocked", e.turned_blocked}});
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
        {"change_time", core::JsonNumber(c.change_time)},
        {"post_time", core::JsonNumber(c.post_time)},
        {"hazards", c.hazards},
        {"collisions", c.collisions},
        {"path_length", core::JsonNumber(c.path_length)},
        {"optimal_length", core::JsonNumber(c.optimal_length)},
        {"detection",
         {{"detections", c.detections},
          {"latency", core::JsonNumber(c.detection_latency)},
          {"false_alarms_before", c.false_alarms_before},
          {"false_alarms_after", c.false_alarms_after},
          {"scans_before_change", c.scans_before}}},
        {"compute_ms", c.compute_ms},
        {"profile_ms",
         {{"sensing", c.sensing_ms},
          {"mapping", c.mapping_ms},
          {"checking", c.checking_ms},
          {"planning", c.planning_ms}}},
        {"decisions", c.decisions},
        {"replans", c.replans},
        {"trips", c.trips},
        {"events", events},
        {"route_before", PathJson(c.route_before)},
        {"route_after", PathJson(c.route_after)}};
  }
  return {{"command", "navigate"},
          {"schema", core::kOutputSchema},
          {"version", core::Version()},
          {"config", NavConfigToJson(r.options.settings)},
          {"scenario",
           {{"name", s.name},
            {"spec", s.spec},
            {"flight", true},
            {"cubes", {s.frame.layers, s.frame.rows, s.frame.cols}},
            {"cube_size", s.frame.cell_size},
            {"episodes", r.options.EpisodeBudget()}}},
          {"optimal_before", core::JsonNumber(r.optimal_before)},
          {"optimal_after", core::JsonNumber(r.optimal_after)},
          {"subgoals_before", r.subgoals_before},
          {"subgoals_after", r.subgoals_after},
          {"controllers", controllers}};
}

}  // namespace volohm::navigation
