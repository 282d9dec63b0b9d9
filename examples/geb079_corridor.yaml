# OctoMap's own scanned building floor (geb079, 0.08 m voxels) as the
# world: a corridor in 0.5 m cells, and a 1 m box dropped on the route.
# The octree path is taken from this file's directory.
name: geb079-corridor
description: "OctoMap's geb079 corridor; a box drops onto the route"
world:
  octree: ../../shared/data/octomap/geb079.bt
  origin: [-8.0, -2.5]
  rows: 10
  cols: 78
  cell_size: 0.5
  obstacle_height: 1.5
  voxel_size: 0.08
robot:
  radius: 0.2
  z_min: 0.2
  z_max: 1.5
sensor:
  beams: 720
  mount_height: 0.5
  range_noise_sd: 0.02
start: [5, 25]
goal: [5, 57]
events:
  - block: [[4, 41], [4, 42], [5, 41], [5, 42]]
