- name: d0
  door_corner_pt_1: [3.6652, 2.4000]
  door_corner_pt_2: [5.0215, 2.4000]
  approach:
    - {from: corridor, point: [3.6652, 2.4000, 0]}
    - {from: room_1, point: [5.0215, 2.4000, 0]}
- name: d1
  door_corner_pt_1: [7.6244, 2.4000]
  door_corner_pt_2: [8.4780, 2.4000]
  approach:
    - {from: corridor, point: [7.6244, 2.4000, 0]}
    - {from: room_2, point: [8.4780, 2.4000, 0]}
- name: d2
  door_corner_pt_1: [12.4555, 2.4000]
  door_corner_pt_2: [13.3718, 2.4000]
  approach:
    - {from: corridor, point: [12.4555, 2.4000, 0]}
    - {from: room_3, point: [13.3718, 2.4000, 0]}
- name: d3
  door_corner_pt_1: [15.2063, 2.4000]
  door_corner_pt_2: [16.1946, 2.4000]
  approach:
    - {from: corridor, point: [15.2063, 2.4000, 0]}
    - {from: room_4, point: [16.1946, 2.4000, 0]}
- name: d4
  door_corner_pt_1: [18.4002, 3.7555]
  door_corner_pt_2: [18.4002, 4.8121]
  approach:
    - {from: room_4, point: [18.4002, 3.7555, 0]}
    - {from: room_5, point: [18.4002, 4.8121, 0]}
- name: d5
  door_corner_pt_1: [0.4854, 0.0000]
  door_corner_pt_2: [1.5683, 0.0000]
  approach:
    - {from: corridor, point: [0.4854, 0.0000, 0]}
    - {from: room_6, point: [1.5683, 0.0000, 0]}
- name: d6
  door_corner_pt_1: [6.1434, 0.0000]
  door_corner_pt_2: [7.0420, 0.0000]
  approach:
    - {from: corridor, point: [6.1434, 0.0000, 0]}
    - {from: room_7, point: [7.0420, 0.0000, 0]}
- name: d7
  door_corner_pt_1: [8.7835, -2.9814]
  door_corner_pt_2: [8.7835, -1.9413]
  approach:
    - {from: room_7, point: [8.7835, -2.9814, 0]}
    - {from: room_8, point: [8.7835, -1.9413, 0]}
- name: d8
  door_corner_pt_1: [14.6347, 0.0000]
  door_corner_pt_2: [15.4862, 0.0000]
  approach:
    - {from: corridor, point: [14.6347, 0.0000, 0]}
    - {from: room_9, point: [15.4862, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [19.5200, 0.0000]
  door_corner_pt_2: [20.4077, 0.0000]
  approach:
    - {from: corridor, point: [19.5200, 0.0000, 0]}
    - {from: room_10, point: [20.4077, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [20.8788, -3.6832]
  door_corner_pt_2: [20.8788, -2.6826]
  approach:
    - {from: room_10, point: [20.8788, -3.6832, 0]}
    - {from: room_11, point: [20.8788, -2.6826, 0]}
- name: d11
  door_corner_pt_1: [0.0000, 0.5769]
  door_corner_pt_2: [0.0000, 1.8438]
  approach:
    - {from: corridor, point: [0.0000, 0.5769, 0]}
    - {from: hall, point: [0.0000, 1.8438, 0]}
