#include "apps/flight_report.h"

#include <algorithm>

#include "apps/navigate_replay.h"
#include "apps/navigate_report.h"
#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/image.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "mapping/map_files.h"
#include "navigation/flight_summary.h"

namespace volohm::apps {
namespace {

// The routes' colours, in the controllers' order (FlightPictureKey).
constexpr core::Rgb kRouteColours[] = {
    {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {148, 103, 189}};
constexpr const char* kRouteColourNames[] = {"blue", "orange", "green",
                                             "purple"};

// A controller's belief at the end, seen from `view` (the top: the
// frame's height; the side: the whole depth of the frame), with every
// controller's route after the change: (x, y) from the top, (x, z) from
// the side.
bool WriteFlightPicture(const navigation::FlightResult& r,
                        mapping::OctreeView view, const std::string& path) {
  // A learner's belief, which covers the most of the volume, else the
  // planner's.
  const navigation::FlightControllerResult* with_belief = nullptr;
  for (const auto& c : r.controllers) {
    if (c.belief_after &&
        (with_belief == nullptr ||
         (c.controller.learns() && !with_belief->controller.learns()))) {
      with_belief = &c;
    }
  }
  if (with_belief == nullptr) return false;
  const mapping::CellFrame3d& f = r.options.scenario.frame;
  const Eigen::Vector3d top = f.origin + f.Size();
  mapping::TopDownMap map;
  if (view == mapping::OctreeView::kTop) {
    mapping::SliceOptions band;
    band.z_min = f.origin.z();
    band.z_max = top.z();
    map = mapping::OctreeTopDown(*with_belief->belief_after, band);
  } else {
    // The slab the routes fly through, and a cube either side.
    double y_min = top.y(), y_max = f.origin.y();
    for (const auto& c : r.controllers) {
      for (const Eigen::Vector3d& p : c.route_after) {
        y_min = std::min(y_min, p.y());
        y_max = std::max(y_max, p.y());
      }
    }
    if (y_min > y_max) std::swap(y_min, y_max);
    map = mapping::OctreeSideView(*with_belief->belief_after, view,
                                  std::max(f.origin.y(), y_min - f.cell_size),
                                  std::min(top.y(), y_max + f.cell_size));
  }
  mapping::TopDownPicture picture = mapping::DrawTopDown(map, 900);
  const auto project = [&](const Eigen::Vector3d& p) {
    return picture.PixelOf(view == mapping::OctreeView::kTop
                               ? Eigen::Vector2d(p.x(), p.y())
                               : Eigen::Vector2d(p.x(), p.z()));
  };
  for (size_t i = 0; i < r.controllers.size(); ++i) {
    const std::vector<Eigen::Vector3d>& route = r.controllers[i].route_after;
    const core::Rgb colour = kRouteColours[i % 4];
    // Each route a few pixels off the one before, so that routes that
    // coincide all show.
    const Eigen::Vector2d shift = Eigen::Vector2d::Constant(3.0 * i);
    for (size_t k = 0; k + 1 < route.size(); ++k) {
      const Eigen::Vector2d a = project(route[k]) + shift;
      const Eigen::Vector2d b = project(route[k + 1]) + shift;
      picture.image.DrawLine(a.x(), a.y(), b.x(), b.y(), colour, 3);
    }
    for (const Eigen::Vector3d& p : route) {
      const Eigen::Vector2d q = project(p) + shift;
      picture.image.DrawDisc(q.x(), q.y(), 3, colour);
    }
  }
  picture.image.WritePng(path);
  return true;
}

}  // namespace

std::string FlightPictureKey(const navigation::FlightResult& r) {
  std::string key;
  for (size_t i = 0; i < r.controllers.size(); ++i) {
    key += (i ? ", " : "") + r.controllers[i].controller.name + " " +
           kRouteColourNames[i % 4];
  }
  return key;
}

std::vector<std::string> WriteFlightOutputs(const std::string& dir,
                                            const navigation::FlightResult& r) {
  core::EnsureDirectory(dir);
  std::vector<std::string> written;
  core::WriteJsonAtomically(dir + "/summary.json",
                            navigation::FlightSummaryJson(r));
  written.push_back("summary.json");
  core::CsvTable trajectory({"controller", "episode", "time", "x", "y", "z"});
  core::CsvTable episodes = EpisodesTable();
  for (const navigation::FlightControllerResult& c : r.controllers) {
    for (const navigation::FlightTrajectoryPoint& p : c.trajectory) {
      trajectory.AddRow({c.controller.name, std::to_string(p.episode),
                         core::Fixed(p.time, 3), core::Fixed(p.position.x(), 3),
                         core::Fixed(p.position.y(), 3),
                         core::Fixed(p.position.z(), 3)});
    }
    AddEpisodeRows(episodes, c.controller.name, c.episodes);
  }
  trajectory.WriteAtomically(dir + "/trajectory.csv");
  episodes.WriteAtomically(dir + "/episodes.csv");
  written.push_back("trajectory.csv");
  written.push_back("episodes.csv");
  WriteReplay(dir + "/replay.html", r);
  written.push_back("replay.html");
  if (WriteFlightPicture(r, mapping::OctreeView::kTop, dir + "/top.png")) {
    written.push_back("top.png");
  }
  if (WriteFlightPicture(r, mapping::OctreeView::kSide, dir + "/side.png")) {
    written.push_back("side.png");
  }
  return written;
}

}  // namespace volohm::apps
