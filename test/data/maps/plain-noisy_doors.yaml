- name: d0
  door_corner_pt_1: [1.5034, 2.0000]
  door_corner_pt_2: [2.3401, 2.0000]
  approach:
    - {from: corridor, point: [1.5034, 2.0000, 0]}
    - {from: room_1, point: [2.3401, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [5.5791, 2.0000]
  door_corner_pt_2: [7.0636, 2.0000]
  approach:
    - {from: corridor, point: [5.5791, 2.0000, 0]}
    - {from: room_2, point: [7.0636, 2.0000, 0]}
- name: d2
  door_corner_pt_1: [9.3925, 2.0000]
  door_corner_pt_2: [10.3838, 2.0000]
  approach:
    - {from: corridor, point: [9.3925, 2.0000, 0]}
    - {from: room_3, point: [10.3838, 2.0000, 0]}
- name: d3
  door_corner_pt_1: [12.8221, 2.0000]
  door_corner_pt_2: [13.8984, 2.0000]
  approach:
    - {from: corridor, point: [12.8221, 2.0000, 0]}
    - {from: room_4, point: [13.8984, 2.0000, 0]}
- name: d4
  door_corner_pt_1: [19.2746, 2.0000]
  door_corner_pt_2: [20.2394, 2.0000]
  approach:
    - {from: corridor, point: [19.2746, 2.0000, 0]}
    - {from: room_5, point: [20.2394, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [26.2172, 2.0000]
  door_corner_pt_2: [27.5161, 2.0000]
  approach:
    - {from: corridor, point: [26.2172, 2.0000, 0]}
    - {from: room_6, point: [27.5161, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [0.4867, 0.0000]
  door_corner_pt_2: [1.3023, 0.0000]
  approach:
    - {from: corridor, point: [0.4867, 0.0000, 0]}
    - {from: room_7, point: [1.3023, 0.0000, 0]}
- name: d7
  door_corner_pt_1: [4.9456, 0.0000]
  door_corner_pt_2: [5.8500, 0.0000]
  approach:
    - {from: corridor, point: [4.9456, 0.0000, 0]}
    - {from: room_8, point: [5.8500, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [9.5195, 0.0000]
  door_corner_pt_2: [10.9993, 0.0000]
  approach:
    - {from: corridor, point: [9.5195, 0.0000, 0]}
    - {from: room_9, point: [10.9993, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [12.6328, 0.0000]
  door_corner_pt_2: [13.6419, 0.0000]
  approach:
    - {from: corridor, point: [12.6328, 0.0000, 0]}
    - {from: room_10, point: [13.6419, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [16.1193, 0.0000]
  door_corner_pt_2: [17.0655, 0.0000]
  approach:
    - {from: corridor, point: [16.1193, 0.0000, 0]}
    - {from: room_11, point: [17.0655, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [19.9311, 0.0000]
  door_corner_pt_2: [20.8068, 0.0000]
  approach:
    - {from: corridor, point: [19.9311, 0.0000, 0]}
    - {from: room_12, point: [20.8068, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [22.6777, 0.0000]
  door_corner_pt_2: [23.7546, 0.0000]
  approach:
    - {from: corridor, point: [22.6777, 0.0000, 0]}
    - {from: room_13, point: [23.7546, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [27.5559, 0.0000]
  door_corner_pt_2: [28.5599, 0.0000]
  approach:
    - {from: corridor, point: [27.5559, 0.0000, 0]}
    - {from: room_14, point: [28.5599, 0.0000, 0]}
