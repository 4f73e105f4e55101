image: furnished-fine.png
resolution: 0.025
origin: [-1.5000, -7.0000, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
