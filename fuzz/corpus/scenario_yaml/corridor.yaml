name: corridor
description: a corridor with a door
world:
  grid: |
    ......
    .####.
    ......
  cell_size: 1.0
robot:
  radius: 0.3
sensor:
  beams: 90
start: [0, 0]
goal: [2, 5]
events:
  - block: [0, 3]
  - unblock: [[1, 2], [1, 3]]
episodes: 50
