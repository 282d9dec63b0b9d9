# A Moving AI benchmark map as the world: random-32-32-20 from the MAPF
# benchmark set, one 1 m cell per map cell ('@' obstacles). Row 0 is the
# map's first line and lies at the lowest y. The map path is taken from
# this file's directory.
name: movingai-random32
description: "Moving AI's random-32-32-20; a 2 x 2 block drops onto the route"
world:
  map: ../../shared/data/movingai/mapf/random-32-32-20.map
  cell_size: 1
  voxel_size: 0.2
sensor:
  beams: 90
  range_noise_sd: 0.02
  scan_spacing: 1
start: [1, 1]
goal: [12, 11]
events:
  - block: [[7, 3], [7, 4], [8, 3], [8, 4]]
timing:
  max_episodes: 150
