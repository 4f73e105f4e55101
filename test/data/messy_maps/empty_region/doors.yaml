- approach:
  - from: corridor
    point: [1.7, 0.85, -1.5708]
  - from: roomA
    point: [1.7, 2.45, 1.5708]
  door_corner_pt_1: [1.2, 1.65]
  door_corner_pt_2: [2.2, 1.65]
  name: dA
- approach:
  - from: corridor
    point: [5.9, 0.85, -1.5708]
  - from: roomB
    point: [5.9, 2.45, 1.5708]
  door_corner_pt_1: [5.4, 1.65]
  door_corner_pt_2: [6.4, 1.65]
  name: dB
- approach:
  - from: roomA
    point: [2.65, 3.3, 3.1416]
  - from: roomB
    point: [4.25, 3.3, 0]
  door_corner_pt_1: [3.45, 2.8]
  door_corner_pt_2: [3.45, 3.8]
  name: dAB
