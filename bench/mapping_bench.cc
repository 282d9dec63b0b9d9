// Scan insertion through the world model against raw OctoMap, and
// change-to-event time.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <chrono>

#include "mapping/change_detector.h"
#include "mapping/range_sensor.h"
#include "mapping/world_model.h"

namespace volohm {
namespace {

// A 20 m x 20 m walled room with a few pillars, and a 1000-beam lidar in its
// middle.
struct Setup {
  Setup() {
    core::Grid<uint8_t> blocked(20, 20, 0);
    for (int i = 0; i < 20; ++i) {
      blocked.at({0, i}) = blocked.at({19, i}) = blocked.at({i, 0}) =
          blocked.at({i, 19}) = 1;
    }
    blocked.at({5, 5}) = blocked.at({12, 14}) = blocked.at({8, 15}) = 1;
    world = mapping::GroundTruthWorld::FromGrid(blocked, {});
    lidar.beams = 1000;
    lidar.max_range = 15;
    lidar.range_noise_sd = 0.02;
    core::Rng rng(3);
    for (int i = 0; i < 16; ++i) {
      scans.push_back(
          mapping::ScanLidar(world, {10.5, 10.5, 0.1 * i}, 0.0, lidar, rng));
    }
  }
  mapping::GroundTruthWorld world;
  mapping::LidarOptions lidar;
  std::vector<mapping::Scan> scans;
};

const Setup& Shared() {
  static const Setup setup;
  return setup;
}

// volohm: WorldModel::Insert, change detection and change reporting included.
void BM_WorldModelInsert(benchmark::State& state) {
  const Setup& s = Shared();
  mapping::WorldModel model;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.Insert(s.scans[i++ % s.scans.size()]));
  }
  state.SetItemsProcessed(state.iterations() * s.lidar.beams);
}
BENCHMARK(BM_WorldModelInsert)->Unit(benchmark::kMicrosecond);

// The same scans through a raw OcTree::insertPointCloud; arg 1 turns OctoMap's
// own change detection on (reset after each scan, as the world model does).
void BM_RawOctomapInsert(benchmark::State& state) {
  const Setup& s = Shared();
  octomap::OcTree tree(0.1);
  const bool change_detection = state.range(0) != 0;
  tree.enableChangeDetection(change_detection);
  std::vector<octomap::Pointcloud> clouds;
  for (const auto& scan : s.scans) {
    octomap::Pointcloud cloud;
    for (const auto& p : scan.hits) cloud.push_back(p.x(), p.y(), p.z());
    for (const auto& p : scan.misses) {
      const Eigen::Vector3d q = scan.origin + (p - scan.origin) * (1.0 + 1e-3);
      cloud.push_back(q.x(), q.y(), q.z());
    }
    clouds.push_back(cloud);
  }
  size_t i = 0;
  for (auto _ : state) {
    const auto& scan = s.scans[i % s.scans.size()];
    tree.insertPointCloud(
        clouds[i++ % clouds.size()],
        octomap::point3d(scan.origin.x(), scan.origin.y(), scan.origin.z()),
        scan.max_range);
    if (change_detection) tree.resetChangeDetection();
  }
  state.SetItemsProcessed(state.iterations() * s.lidar.beams);
}
BENCHMARK(BM_RawOctomapInsert)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("change_detection")
    ->Unit(benchmark::kMicrosecond);

// From the end of the insertion that confirms a new obstacle to its OmEvent:
// the time of the ChangeDetector::Observe call that returns the event (manual
// time), 1000-beam scans at 0.1 m.
void BM_ChangeToEvent(benchmark::State& state) {
  const Setup& s = Shared();
  mapping::CellFrame frame;
  frame.rows = frame.cols = 20;
  mapping::GroundTruthWorld changed = s.world;
  changed.AddBox({{13.02, 10.02, 0}, {13.98, 10.98, 1}});
  int scans_to_event = 0;
  for (auto _ : state) {
    mapping::WorldModel model;
    mapping::ChangeDetector detector(frame);
    for (int i = 0; i < 8; ++i)
      detector.Observe(model, model.Insert(s.scans[i]), i);
    core::Rng rng(5);
    double seconds = 0;
    for (int i = 0; i < 50; ++i) {
      const auto changes = model.Insert(
          mapping::ScanLidar(changed, {10.5, 10.5, 0}, 0.0, s.lidar, rng));
      const auto start = std::chrono::steady_clock::now();
      const auto event = detector.Observe(model, changes, 8 + i);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                              start)
                    .count();
      if (event) {
        scans_to_event = i + 1;
        break;
      }
    }
    if (scans_to_event == 0) state.SkipWithError("no event within 50 scans");
    state.SetIterationTime(seconds);
  }
  state.counters["scans_to_event"] = scans_to_event;
}
BENCHMARK(BM_ChangeToEvent)
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace volohm
