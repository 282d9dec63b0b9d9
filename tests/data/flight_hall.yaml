# A 6 x 3 x 3 m hall of 1 m cubes; the drone flies along x at 1.7 m, and a
# wall 2 m high rises across the hall: the route climbs over it.
name: hall
description: a wall rises across a small hall; the drone climbs over it
volume:
  origin: [0, 0, 0.2]   # one voxel above the floor, whose voxels flicker
  cubes: [3, 3, 6]   # layers, rows, cols
  cube_size: 1.0
  voxel_size: 0.2
drone:
  radius: 0.25
  speed: 1.0
sensor:
  rings: 6
  beams: 36
  vertical_fov: 1.6
  max_range: 6.0
  mount_height: 0.0
  range_noise_sd: 0.01
start: [1, 1, 0]
goal: [1, 1, 5]
events:
  - block: [[2.05, 0.0, 0.0], [2.95, 3.0, 2.0]]
timing:
  min_episodes: 5
  max_episodes: 200
episodes: 150
diagonal: true
