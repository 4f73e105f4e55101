- name: d0
  door_corner_pt_1: [1.1191, 2.0000]
  door_corner_pt_2: [2.0740, 2.0000]
  approach:
    - {from: corridor, point: [1.1191, 2.0000, 0]}
    - {from: room_1, point: [2.0740, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [4.6192, 2.4933]
  door_corner_pt_2: [4.6192, 3.3962]
  approach:
    - {from: room_1, point: [4.6192, 2.4933, 0]}
    - {from: room_2, point: [4.6192, 3.3962, 0]}
- name: d2
  door_corner_pt_1: [7.1737, 2.0000]
  door_corner_pt_2: [7.9799, 2.0000]
  approach:
    - {from: corridor, point: [7.1737, 2.0000, 0]}
    - {from: room_2, point: [7.9799, 2.0000, 0]}
- name: d3
  door_corner_pt_1: [11.2593, 2.0000]
  door_corner_pt_2: [12.3413, 2.0000]
  approach:
    - {from: corridor, point: [11.2593, 2.0000, 0]}
    - {from: room_3, point: [12.3413, 2.0000, 0]}
- name: d4
  door_corner_pt_1: [15.1087, 2.0000]
  door_corner_pt_2: [15.9841, 2.0000]
  approach:
    - {from: corridor, point: [15.1087, 2.0000, 0]}
    - {from: room_4, point: [15.9841, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [19.7144, 2.0000]
  door_corner_pt_2: [20.5943, 2.0000]
  approach:
    - {from: corridor, point: [19.7144, 2.0000, 0]}
    - {from: room_5, point: [20.5943, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [25.6803, 2.0000]
  door_corner_pt_2: [26.7330, 2.0000]
  approach:
    - {from: corridor, point: [25.6803, 2.0000, 0]}
    - {from: room_6, point: [26.7330, 2.0000, 0]}
- name: d7
  door_corner_pt_1: [1.5048, 0.0000]
  door_corner_pt_2: [2.3277, 0.0000]
  approach:
    - {from: corridor, point: [1.5048, 0.0000, 0]}
    - {from: room_7, point: [2.3277, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [6.3657, 0.0000]
  door_corner_pt_2: [7.2203, 0.0000]
  approach:
    - {from: corridor, point: [6.3657, 0.0000, 0]}
    - {from: room_8, point: [7.2203, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [11.9323, 0.0000]
  door_corner_pt_2: [12.9879, 0.0000]
  approach:
    - {from: corridor, point: [11.9323, 0.0000, 0]}
    - {from: room_9, point: [12.9879, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [15.9796, 0.0000]
  door_corner_pt_2: [17.3956, 0.0000]
  approach:
    - {from: corridor, point: [15.9796, 0.0000, 0]}
    - {from: room_10, point: [17.3956, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [20.0334, 0.0000]
  door_corner_pt_2: [21.0417, 0.0000]
  approach:
    - {from: corridor, point: [20.0334, 0.0000, 0]}
    - {from: room_11, point: [21.0417, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [23.9478, -4.7142]
  door_corner_pt_2: [23.9478, -3.7534]
  approach:
    - {from: room_11, point: [23.9478, -4.7142, 0]}
    - {from: room_12, point: [23.9478, -3.7534, 0]}
- name: d13
  door_corner_pt_1: [30.0000, 3.1159]
  door_corner_pt_2: [30.0000, 4.0411]
  approach:
    - {from: corridor, point: [30.0000, 3.1159, 0]}
    - {from: room_13, point: [30.0000, 4.0411, 0]}
- name: d14
  door_corner_pt_1: [30.0000, 6.0119]
  door_corner_pt_2: [30.0000, 6.9940]
  approach:
    - {from: corridor, point: [30.0000, 6.0119, 0]}
    - {from: room_14, point: [30.0000, 6.9940, 0]}
- name: d15
  door_corner_pt_1: [30.0000, 10.9816]
  door_corner_pt_2: [30.0000, 11.9301]
  approach:
    - {from: corridor, point: [30.0000, 10.9816, 0]}
    - {from: room_15, point: [30.0000, 11.9301, 0]}
