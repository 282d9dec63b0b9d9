#include "apps/map_command.h"

#include <iostream>
#include <memory>
#include <vector>

#include "core/check.h"
#include "mapping/map_files.h"
#include "mapping/world_model.h"

namespace volohm::apps {
namespace {

struct MapFlags {
  std::string file;
  std::string out;
  std::string convert_in;
  std::string convert_out;
  mapping::SliceOptions slice;
  mapping::GridWorldOptions world;
  double resolution = 0.1;
  int max_side = 1024;
  std::string view = "top";
  std::vector<double> slab;  // side and front views: metres along the sight
};

}  // namespace

std::function<int()> AddMapCommand(CLI::App& app) {
  auto flags = std::make_shared<MapFlags>();
  CLI::App* cmd =
      app.add_subcommand("map",
                         "Look at and convert maps: FrozenLake (4x4, 8x8 or a "
                         "file), Moving AI .map, OctoMap .bt/.ot and ROS "
                         "map_server maps (.yaml naming a PGM).");
  cmd->require_subcommand(1);
  const auto add_slice = [&](CLI::App* sub) {
    sub->add_option(
           "--z-min", flags->slice.z_min,
           "lower edge of the height band an octree is projected from, metres")
        ->capture_default_str();
    sub->add_option("--z-max", flags->slice.z_max,
                    "upper edge of the height band, metres")
        ->capture_default_str();
  };
  CLI::App* info = cmd->add_subcommand(
      "info",
      "Size, resolution, occupied/free/unknown cells and bounds of a map.");
  info->add_option("FILE", flags->file, "the map")->required();
  add_slice(info);
  CLI::App* render = cmd->add_subcommand(
      "render",
      "A PNG: blocked black, free white, unknown grey; top-down (octrees: the "
      "occupancy slice of the height band, north up), or an octree's side or "
      "front view (--view).");
  render->add_option("FILE", flags->file, "the map")->required();
  render->add_option("--out", flags->out, "the PNG to write")->required();
  render
      ->add_option("--max-side", flags->max_side,
                   "pixels on the longer side, at most")
      ->capture_default_str()
      ->check(CLI::Range(16, 16384));
  render
      ->add_option(
          "--view", flags->view,
          "octrees: top (the height band from above), side (seen along y "
          "through --slab: x across, z up) or front (along x: y "
          "across, z up)")
      ->capture_default_str()
      ->check(CLI::IsMember({"top", "side", "front"}));
  render
      ->add_option("--slab", flags->slab,
                   "side and front views: MIN MAX, the metres of y (side) or x "
                   "(front) seen through; default: 1 m at the middle of the "
                   "octree's bounds")
      ->expected(2);
  add_slice(render);
  CLI::App* convert =
      cmd->add_subcommand("convert",
                          "A grid into a .bt/.ot ground-truth octree; a "
                          ".bt/.ot into a Moving AI .map slice (blocked @, "
                          "unknown O, free .); any map into a ROS map_server "
                          ".yaml and .pgm (map_saver's trinary format); a "
                          "map_server map into an octree at its own "
                          "resolution and origin (unknown stays unknown).");
  convert->add_option("IN", flags->convert_in, "the map to read")->required();
  convert
      ->add_option("OUT", flags->convert_out,
                   "the map to write (.bt, .ot, .map or .yaml)")
      ->required();
  convert
      ->add_option("--cell-size", flags->world.cell_size,
                   "grid to octree: metres per cell")
      ->capture_default_str();
  convert
      ->add_option("--obstacle-height", flags->world.obstacle_height,
                   "grid to octree: obstacle height, metres")
      ->capture_default_str();
  convert
      ->add_option("--resolution", flags->resolution,
                   "grid to octree: voxel size, metres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  add_slice(convert);
  return [=] {
    if (info->parsed()) {
      std::cout << mapping::FormatMapInfo(
          flags->file, mapping::DescribeMap(flags->file, flags->slice));
    } else if (render->parsed()) {
      const mapping::OctreeView view = mapping::ParseOctreeView(flags->view);
      VOLOHM_THROW_UNLESS(
          view != mapping::OctreeView::kTop || flags->slab.empty(),
          "--slab is for the side and front views; expected --view side or "
          "front with it");
      if (view == mapping::OctreeView::kTop) {
        mapping::RenderTopDown(mapping::LoadTopDown(flags->file, flags->slice),
                               flags->out, flags->max_side);
      } else {
        VOLOHM_THROW_UNLESS(
            mapping::DetectMapFormat(flags->file) ==
                mapping::MapFormat::kOctree,
            flags->file << ": --view " << flags->view
                        << " needs an octree (.bt or .ot); a grid map has "
                           "only the top view");
        const mapping::WorldModel model =
            mapping::WorldModel::Load(flags->file);
        std::vector<double> slab = flags->slab;
        if (slab.empty()) {
          Eigen::Vector3d lo, hi;
          model.Bounds(lo, hi);
          const int along = view == mapping::OctreeView::kSide ? 1 : 0;
          const double middle = 0.5 * (lo[along] + hi[along]);
          slab = {middle - 0.5, middle + 0.5};
        }
        mapping::RenderTopDown(
            mapping::OctreeSideView(model, view, slab[0], slab[1]), flags->out,
            flags->max_side);
      }
      std::cout << "Wrote " << flags->out << "\n";
    } else {
      mapping::ConvertMap(flags->convert_in, flags->convert_out, flags->slice,
                          flags->world, flags->resolution);
      std::cout << "Wrote " << flags->convert_out << "\n";
    }
    return 0;
  };
}

}  // namespace volohm::apps
