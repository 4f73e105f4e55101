- approach:
  - from: corridor
    point: [1.7, 0.85, -1.5708]
  - from: lab
    point: [1.7, 2.45, 1.5708]
  door_corner_pt_1: [1.2, 1.65]
  door_corner_pt_2: [2.2, 1.65]
  name: dA
- approach:
  - from: corridor
    point: [5.9, 0.85, -1.5708]
  - from: lab
    point: [5.9, 2.45, 1.5708]
  door_corner_pt_1: [5.3, 1.65]
  door_corner_pt_2: [6.1, 1.65]
  name: dB
- approach:
  - from: lab
    point: [2.65, 3.3, 3.1416]
  - from: lab
    point: [4.25, 3.3, 0]
  door_corner_pt_1: [3.45, 2.8]
  door_corner_pt_2: [3.45, 3.8]
  name: dAB
- approach:
  - from: corridor
    point: [4, 0.4, 1.5708]
  - from: lab
    point: [4, 1.3, -1.5708]
  door_corner_pt_1: [3.5, 0.85]
  door_corner_pt_2: [4.5, 0.85]
  name: dOld
