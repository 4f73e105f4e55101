image: ../../../worlds/maps/bwi-floors/2/2.pgm
resolution: 0.05
origin: [-53.95, -29.15, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
