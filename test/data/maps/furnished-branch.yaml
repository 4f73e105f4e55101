image: furnished-branch.png
resolution: 0.05
origin: [-1.5000, -6.7500, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
