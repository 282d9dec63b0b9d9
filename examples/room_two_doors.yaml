# A room with two doors in its east wall. The robot learns the near door;
# then it shuts, and the far door is the only way out to the goal.
name: room-two-doors
description: "a room with two doors; the near one shuts once the route is learnt"
world:
  grid: |
    .......#...
    .......#...
    ...........
    .......#...
    .......#...
    .......#...
    ...........
    .......#...
  cell_size: 1.0        # metres per cell
  obstacle_height: 1.0  # metres
  voxel_size: 0.2       # the belief's resolution, metres
robot:
  radius: 0.3
sensor:
  beams: 90
  max_range: 8.0
  range_noise_sd: 0.02
  scan_spacing: 1.0
start: [2, 1]
goal: [2, 10]
events:
  - block: [2, 7]       # the near door (row 2) shuts; row 6 stays open
episodes: 100
