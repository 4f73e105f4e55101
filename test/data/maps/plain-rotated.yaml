image: plain-rotated.png
resolution: 0.05
origin: [-3.5500, -6.5500, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
