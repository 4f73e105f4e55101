image: furnished-hall.png
resolution: 0.05
origin: [-10.6000, -6.6500, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
