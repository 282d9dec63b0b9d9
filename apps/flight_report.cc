#include "apps/flight_report.h"

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "navigation/flight_summary.h"

namespace volohm::apps {

std::vector<std::string> WriteFlightOutputs(const std::string& dir,
                                            const navigation::FlightResult& r) {
  core::EnsureDirectory(dir);
  std::vector<std::string> written;
  core::WriteJsonAtomically(dir + "/summary.json",
                            navigation::FlightSummaryJson(r));
  written.push_back("summary.json");
  core::CsvTable trajectory({"controller", "episode", "time", "x", "y", "z"});
  core::CsvTable episodes({"controller", "episode", "post_event", "return",
                           "steps", "epsilon", "outcome", "sim_time"});
  for (const navigation::FlightControllerResult& c : r.controllers) {
    for (const navigation::FlightTrajectoryPoint& p : c.trajectory) {
      trajectory.AddRow({c.controller.name, std::to_string(p.episode),
                         core::Fixed(p.time, 3), core::Fixed(p.position.x(), 3),
                         core::Fixed(p.position.y(), 3),
                         core::Fixed(p.position.z(), 3)});
    }
    for (const navigation::NavEpisodeRecord& e : c.episodes) {
      episodes.AddRow(
          {c.controller.name, std::to_string(e.index), e.post_event ? "1" : "0",
           core::Fixed(e.episode_return, 3), std::to_string(e.steps),
           core::Fixed(e.epsilon, 4), e.outcome, core::Fixed(e.sim_time, 2)});
    }
  }
  trajectory.WriteAtomically(dir + "/trajectory.csv");
  episodes.WriteAtomically(dir + "/episodes.csv");
  written.push_back("trajectory.csv");
  written.push_back("episodes.csv");
  return written;
}

}  // namespace volohm::apps
