image: map.pgm
mode: trinary
resolution: 0.1
origin: [-5.1, -4.1, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
