# A ROS map_server map as the world: maps/geb079_map.yaml is OctoMap's
# geb079 building floor as a SLAM package would save it (8 cm pixels, PGM
# plus YAML; written by `volohm map convert geb079.bt geb079_map.yaml
# --z-min 0.2 --z-max 1.5`). Occupied and unknown pixels are walls of
# world.obstacle_height; the abstract grid of 0.5 m cells starts at
# world.origin (default: the map's own origin).
name: ros-map-corridor
description: "geb079 as a ROS map_server map; a box drops onto the corridor"
world:
  map: maps/geb079_map.yaml
  origin: [-8.0, -2.5]
  rows: 10
  cols: 76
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
