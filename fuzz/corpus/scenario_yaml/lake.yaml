name: lake
world:
  grid: |
    S...
    .#.#
    ...#
    #..G
  voxel_size: 0.2
start: [0, 0]
goal: [3, 3]
events:
  - block: [1, 2]
