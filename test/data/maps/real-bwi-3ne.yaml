image: ../../../worlds/maps/bwi-3ne/3ne.pgm
resolution: 0.05
origin: [-13.15, -2, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
