- name: d0
  door_corner_pt_1: [1.3708, 1.5000]
  door_corner_pt_2: [2.8662, 1.5000]
  approach:
    - {from: corridor, point: [1.3708, 1.5000, 0]}
    - {from: room_1, point: [2.8662, 1.5000, 0]}
- name: d1
  door_corner_pt_1: [5.5370, 5.0505]
  door_corner_pt_2: [5.5370, 5.9819]
  approach:
    - {from: room_1, point: [5.5370, 5.0505, 0]}
    - {from: room_2, point: [5.5370, 5.9819, 0]}
- name: d2
  door_corner_pt_1: [12.2251, 1.5000]
  door_corner_pt_2: [13.2693, 1.5000]
  approach:
    - {from: corridor, point: [12.2251, 1.5000, 0]}
    - {from: room_3, point: [13.2693, 1.5000, 0]}
- name: d3
  door_corner_pt_1: [15.5742, 1.5000]
  door_corner_pt_2: [16.9357, 1.5000]
  approach:
    - {from: corridor, point: [15.5742, 1.5000, 0]}
    - {from: room_4, point: [16.9357, 1.5000, 0]}
- name: d4
  door_corner_pt_1: [17.6159, 5.5619]
  door_corner_pt_2: [17.6159, 6.5416]
  approach:
    - {from: room_4, point: [17.6159, 5.5619, 0]}
    - {from: room_5, point: [17.6159, 6.5416, 0]}
- name: d5
  door_corner_pt_1: [23.4446, 4.6704]
  door_corner_pt_2: [23.4446, 5.6355]
  approach:
    - {from: room_5, point: [23.4446, 4.6704, 0]}
    - {from: room_6, point: [23.4446, 5.6355, 0]}
- name: d6
  door_corner_pt_1: [27.4485, 1.5000]
  door_corner_pt_2: [28.2640, 1.5000]
  approach:
    - {from: corridor, point: [27.4485, 1.5000, 0]}
    - {from: room_6, point: [28.2640, 1.5000, 0]}
- name: d7
  door_corner_pt_1: [2.6201, 0.0000]
  door_corner_pt_2: [3.6434, 0.0000]
  approach:
    - {from: corridor, point: [2.6201, 0.0000, 0]}
    - {from: room_7, point: [3.6434, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [7.0632, 0.0000]
  door_corner_pt_2: [8.3746, 0.0000]
  approach:
    - {from: corridor, point: [7.0632, 0.0000, 0]}
    - {from: room_8, point: [8.3746, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [12.2835, 0.0000]
  door_corner_pt_2: [13.2514, 0.0000]
  approach:
    - {from: corridor, point: [12.2835, 0.0000, 0]}
    - {from: room_9, point: [13.2514, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [15.7031, 0.0000]
  door_corner_pt_2: [16.7921, 0.0000]
  approach:
    - {from: corridor, point: [15.7031, 0.0000, 0]}
    - {from: room_10, point: [16.7921, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [22.6380, 0.0000]
  door_corner_pt_2: [23.4942, 0.0000]
  approach:
    - {from: corridor, point: [22.6380, 0.0000, 0]}
    - {from: room_11, point: [23.4942, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [26.6522, 0.0000]
  door_corner_pt_2: [27.5797, 0.0000]
  approach:
    - {from: corridor, point: [26.6522, 0.0000, 0]}
    - {from: room_12, point: [27.5797, 0.0000, 0]}
