- name: d0
  door_corner_pt_1: [2.0048, 2.0000]
  door_corner_pt_2: [2.9765, 2.0000]
  approach:
    - {from: corridor, point: [2.0048, 2.0000, 0]}
    - {from: room_1, point: [2.9765, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [6.0428, 2.0000]
  door_corner_pt_2: [6.9624, 2.0000]
  approach:
    - {from: corridor, point: [6.0428, 2.0000, 0]}
    - {from: room_2, point: [6.9624, 2.0000, 0]}
- name: d2
  door_corner_pt_1: [11.0102, 2.0000]
  door_corner_pt_2: [12.2998, 2.0000]
  approach:
    - {from: corridor, point: [11.0102, 2.0000, 0]}
    - {from: room_3, point: [12.2998, 2.0000, 0]}
- name: d3
  door_corner_pt_1: [15.0971, 2.0000]
  door_corner_pt_2: [16.0976, 2.0000]
  approach:
    - {from: corridor, point: [15.0971, 2.0000, 0]}
    - {from: room_4, point: [16.0976, 2.0000, 0]}
- name: d4
  door_corner_pt_1: [22.4948, 2.0000]
  door_corner_pt_2: [23.3037, 2.0000]
  approach:
    - {from: corridor, point: [22.4948, 2.0000, 0]}
    - {from: room_5, point: [23.3037, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [25.1226, 2.0000]
  door_corner_pt_2: [26.1995, 2.0000]
  approach:
    - {from: corridor, point: [25.1226, 2.0000, 0]}
    - {from: room_6, point: [26.1995, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [2.8786, 0.0000]
  door_corner_pt_2: [3.8749, 0.0000]
  approach:
    - {from: corridor, point: [2.8786, 0.0000, 0]}
    - {from: room_7, point: [3.8749, 0.0000, 0]}
- name: d7
  door_corner_pt_1: [6.0425, 0.0000]
  door_corner_pt_2: [6.9714, 0.0000]
  approach:
    - {from: corridor, point: [6.0425, 0.0000, 0]}
    - {from: room_8, point: [6.9714, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [10.5798, -1.8936]
  door_corner_pt_2: [10.5798, -0.8583]
  approach:
    - {from: room_8, point: [10.5798, -1.8936, 0]}
    - {from: room_9, point: [10.5798, -0.8583, 0]}
- name: d9
  door_corner_pt_1: [15.3420, 0.0000]
  door_corner_pt_2: [16.2817, 0.0000]
  approach:
    - {from: corridor, point: [15.3420, 0.0000, 0]}
    - {from: room_10, point: [16.2817, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [18.1095, 0.0000]
  door_corner_pt_2: [19.1776, 0.0000]
  approach:
    - {from: corridor, point: [18.1095, 0.0000, 0]}
    - {from: room_11, point: [19.1776, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [26.3413, 0.0000]
  door_corner_pt_2: [27.1574, 0.0000]
  approach:
    - {from: corridor, point: [26.3413, 0.0000, 0]}
    - {from: room_12, point: [27.1574, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [30.0000, 4.0682]
  door_corner_pt_2: [30.0000, 5.0374]
  approach:
    - {from: corridor, point: [30.0000, 4.0682, 0]}
    - {from: room_13, point: [30.0000, 5.0374, 0]}
- name: d13
  door_corner_pt_1: [30.0000, 8.5110]
  door_corner_pt_2: [30.0000, 9.3308]
  approach:
    - {from: corridor, point: [30.0000, 8.5110, 0]}
    - {from: room_14, point: [30.0000, 9.3308, 0]}
