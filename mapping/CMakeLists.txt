find_package(octomap REQUIRED)
find_package(PNG REQUIRED)
add_library(volohm_mapping
  cell_change_logic.cc
  cell_frame_3d.cc
  change_detector.cc
  change_detector_3d.cc
  forest.cc
  grid_abstraction.cc
  grid_abstraction_3d.cc
  map_files.cc
  map_image.cc
  map_server.cc
  ground_truth_world.cc
  movingai.cc
  range_sensor.cc
  world_model.cc
  internal/box_grid.cc
  internal/occupied_voxels.cc
  internal/octree_file_check.cc
  internal/scan_insertion.cc
  internal/voxel_mirror.cc)
target_link_libraries(volohm_mapping
  PUBLIC volohm_core
  PRIVATE octomap octomath PNG::PNG)
