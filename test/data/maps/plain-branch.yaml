image: plain-branch.png
resolution: 0.05
origin: [-1.5000, -5.4500, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
