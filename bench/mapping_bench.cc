// Scan insertion through the world model against raw OctoMap, and
// change-to-event time.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "mapping/change_detector.h"
#include "mapping/grid_abstraction.h"
#include "mapping/map_files.h"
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

// A scan as the point cloud a raw insertPointCloud takes: the hits, and the
// misses just past max range (which OctoMap then clips to it).
octomap::Pointcloud CloudOf(const mapping::Scan& scan) {
  octomap::Pointcloud cloud;
  for (const auto& p : scan.hits) cloud.push_back(p.x(), p.y(), p.z());
  for (const auto& p : scan.misses) {
    const Eigen::Vector3d q = scan.origin + (p - scan.origin) * (1.0 + 1e-3);
    cloud.push_back(q.x(), q.y(), q.z());
  }
  return cloud;
}

// `scans` through a raw OcTree::insertPointCloud at 0.1 m, OctoMap's own
// change detection on or off (reset after each scan, as the world model
// does).
void RawInsertLoop(benchmark::State& state,
                   const std::vector<mapping::Scan>& scans,
                   bool change_detection) {
  octomap::OcTree tree(0.1);
  tree.enableChangeDetection(change_detection);
  std::vector<octomap::Pointcloud> clouds;
  for (const auto& scan : scans) clouds.push_back(CloudOf(scan));
  size_t i = 0;
  for (auto _ : state) {
    const auto& scan = scans[i % scans.size()];
    tree.insertPointCloud(
        clouds[i++ % clouds.size()],
        octomap::point3d(scan.origin.x(), scan.origin.y(), scan.origin.z()),
        scan.max_range);
    if (change_detection) tree.resetChangeDetection();
  }
}

// The same scans through a raw OcTree::insertPointCloud; arg 1 turns OctoMap's
// own change detection on.
void BM_RawOctomapInsert(benchmark::State& state) {
  const Setup& s = Shared();
  RawInsertLoop(state, s.scans, state.range(0) != 0);
  state.SetItemsProcessed(state.iterations() * s.lidar.beams);
}
BENCHMARK(BM_RawOctomapInsert)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("change_detection")
    ->Unit(benchmark::kMicrosecond);

// Issue 20's frame: a drone's 64 x 48 depth camera (2 cm noise) in a 10 m x
// 10 m x 4 m room of shelves and hanging boxes, 16 frames from 16 poses at
// 0.6-3 m on a circle clear of the shelves; arg 0 inserts them through
// WorldModel::Insert (change detection and reporting included), arg 1 through
// OctoMap's insertPointCloud with its change detection. Items are pixels.
void BM_DepthFrameInsert(benchmark::State& state) {
  static const std::vector<mapping::Scan> frames = [] {
    mapping::GroundTruthWorld world;
    world.AddBox({{-1, -1, -0.2}, {11, 11, 0}});
    for (int i = 0; i < 4; ++i) {
      world.AddBox({{1.0 + 2.3 * i, 2, 0}, {1.6 + 2.3 * i, 8, 0.8 + 0.7 * i}});
      world.AddBox({{2.0 * i + 1, 8.6, 2.2}, {2.0 * i + 1.5, 9.2, 2.8}});
    }
    mapping::DepthCameraOptions camera;
    camera.rows = 48;
    camera.cols = 64;
    camera.max_range = 8;
    camera.range_noise_sd = 0.02;
    core::Rng rng(5);
    std::vector<mapping::Scan> scans;
    for (int i = 0; i < 16; ++i) {
      const double a = 2 * M_PI * i / 16;
      camera.pitch = 0.1 * (i % 4);
      scans.push_back(mapping::ScanDepthCamera(
          world, {5 + 4.4 * std::cos(a), 5 + 4.4 * std::sin(a), a + M_PI},
          0.6 + 0.8 * (i % 4) - camera.mount_height, camera, rng));
    }
    return scans;
  }();
  if (state.range(0) == 0) {
    mapping::WorldModel model;
    size_t i = 0;
    for (auto _ : state) {
      benchmark::DoNotOptimize(model.Insert(frames[i++ % frames.size()]));
    }
  } else {
    RawInsertLoop(state, frames, /*change_detection=*/true);
  }
  state.SetItemsProcessed(state.iterations() * 64 * 48);
}
BENCHMARK(BM_DepthFrameInsert)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("raw_octomap")
    ->Unit(benchmark::kMicrosecond);

// A 720-beam level lidar's rays into geb079's truth octree (0.08 m) from 64
// places in its corridor: OctoMap's castRay (arg 0), and the same walk over
// the bitset of the occupied voxels (arg 1, WorldModel::IndexOccupiedVoxels);
// items are rays.
void BM_Geb079TruthRays(benchmark::State& state) {
  static const mapping::WorldModel octree = mapping::WorldModel::Load(
      std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt");
  static const mapping::WorldModel indexed = [] {
    mapping::WorldModel model = octree;
    model.IndexOccupiedVoxels();
    return model;
  }();
  const mapping::WorldModel& model = state.range(0) ? indexed : octree;
  core::Rng rng(5);
  std::vector<Eigen::Vector3d> origins(64);
  for (auto& o : origins)
    o = {rng.Uniform(-7, 30), rng.Uniform(-1.5, 1.5), 0.5};
  long rays = 0, hits = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& origin = origins[rays / 720 % origins.size()];
    const double angle = 2 * M_PI * (rays % 720) / 720;
    hits += model.CastRay(origin, {std::cos(angle), std::sin(angle), 0}, 8.0)
                .has_value();
    ++rays;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_share"] = static_cast<double>(hits) / rays;
}
BENCHMARK(BM_Geb079TruthRays)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("bitset")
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

namespace volohm {
namespace {

// A known side x side metre world (1 m cells, a wall every 5 cells with gaps)
// at 0.2 m, and the changes of one scan that sees a new box near (5.5, 2.5).
struct AbstractionSetup {
  explicit AbstractionSetup(int side) {
    const double resolution = 0.2;
    core::Grid<uint8_t> blocked(side, side, 0);
    for (int r = 0; r < side; ++r) {
      for (int c = 0; c < side; ++c)
        blocked.at({r, c}) = (c % 5 == 0 && r % 7 != 3) ? 1 : 0;
    }
    mapping::GridWorldOptions grid;
    grid.obstacle_height = 0.4;
    model = std::make_unique<mapping::WorldModel>(
        mapping::GridToOctree(blocked, grid, resolution));
    world = mapping::GroundTruthWorld::FromGrid(blocked, grid);
    options.frame.rows = options.frame.cols = side;
    options.frame.z_min = 0.05;
    options.frame.z_max = 0.4;
    options.robot_radius = 0.3;
  }
  std::unique_ptr<mapping::WorldModel> model;
  mapping::GroundTruthWorld world;
  mapping::GridAbstractionOptions options;
};

// Incremental update after a one-box change: its cost follows the change, not
// the map. The changes of the scans that see the box are merged and applied to
// a copy of the abstraction built before them.
void BM_AbstractionUpdateOneBox(benchmark::State& state) {
  AbstractionSetup setup(static_cast<int>(state.range(0)));
  const mapping::GridAbstraction before(*setup.model, setup.options);
  setup.world.AddBox({{6.1, 2.1, 0}, {6.9, 2.9, 0.4}});
  mapping::LidarOptions lidar;
  lidar.beams = 360;
  lidar.mount_height = 0.2;
  lidar.max_range = 4;
  core::Rng rng(2);
  mapping::VoxelChanges merged;
  for (int i = 0; i < 6; ++i) {
    const auto c = setup.model->Insert(
        mapping::ScanLidar(setup.world, {8.5, 2.5, 0}, 0.0, lidar, rng));
    using List = std::vector<Eigen::Vector3d> mapping::VoxelChanges::*;
    for (const List list :
         {&mapping::VoxelChanges::occupied, &mapping::VoxelChanges::freed,
          &mapping::VoxelChanges::discovered,
          &mapping::VoxelChanges::newly_free}) {
      (merged.*list)
          .insert((merged.*list).end(), (c.*list).begin(), (c.*list).end());
    }
  }
  int changed_cells = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mapping::GridAbstraction abstraction = before;
    state.ResumeTiming();
    changed_cells =
        static_cast<int>(abstraction.Update(*setup.model, merged).size());
    state.counters["columns_recomputed"] = abstraction.columns_recomputed();
    state.counters["cells_recomputed"] = abstraction.cells_recomputed();
  }
  state.counters["cells_changed"] = changed_cells;
  state.counters["map_cells"] = state.range(0) * state.range(0);
}
BENCHMARK(BM_AbstractionUpdateOneBox)
    ->Arg(20)
    ->Arg(80)
    ->ArgName("side_m")
    ->Unit(benchmark::kMicrosecond);

// For contrast: the same abstraction rebuilt from the whole octree.
void BM_AbstractionRebuild(benchmark::State& state) {
  AbstractionSetup setup(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        mapping::GridAbstraction(*setup.model, setup.options));
  }
  state.counters["map_cells"] = state.range(0) * state.range(0);
}
BENCHMARK(BM_AbstractionRebuild)
    ->Arg(20)
    ->Arg(80)
    ->ArgName("side_m")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace volohm
