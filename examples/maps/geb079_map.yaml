image: geb079_map.pgm
mode: trinary
resolution: 0.08
origin: [-8.0, -7.52, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
