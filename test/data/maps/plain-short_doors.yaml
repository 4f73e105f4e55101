- name: d0
  door_corner_pt_1: [2.9714, 1.8000]
  door_corner_pt_2: [3.8103, 1.8000]
  approach:
    - {from: corridor, point: [2.9714, 1.8000, 0]}
    - {from: room_1, point: [3.8103, 1.8000, 0]}
- name: d1
  door_corner_pt_1: [5.6257, 1.8000]
  door_corner_pt_2: [6.6245, 1.8000]
  approach:
    - {from: corridor, point: [5.6257, 1.8000, 0]}
    - {from: room_2, point: [6.6245, 1.8000, 0]}
- name: d2
  door_corner_pt_1: [10.4203, 1.8000]
  door_corner_pt_2: [11.3740, 1.8000]
  approach:
    - {from: corridor, point: [10.4203, 1.8000, 0]}
    - {from: room_3, point: [11.3740, 1.8000, 0]}
- name: d3
  door_corner_pt_1: [14.4566, 1.8000]
  door_corner_pt_2: [15.4227, 1.8000]
  approach:
    - {from: corridor, point: [14.4566, 1.8000, 0]}
    - {from: room_4, point: [15.4227, 1.8000, 0]}
- name: d4
  door_corner_pt_1: [2.0878, 0.0000]
  door_corner_pt_2: [2.9127, 0.0000]
  approach:
    - {from: corridor, point: [2.0878, 0.0000, 0]}
    - {from: room_5, point: [2.9127, 0.0000, 0]}
- name: d5
  door_corner_pt_1: [3.5530, -3.9068]
  door_corner_pt_2: [3.5530, -2.9048]
  approach:
    - {from: room_5, point: [3.5530, -3.9068, 0]}
    - {from: room_6, point: [3.5530, -2.9048, 0]}
- name: d6
  door_corner_pt_1: [4.7372, 0.0000]
  door_corner_pt_2: [5.5471, 0.0000]
  approach:
    - {from: corridor, point: [4.7372, 0.0000, 0]}
    - {from: room_6, point: [5.5471, 0.0000, 0]}
- name: d7
  door_corner_pt_1: [10.4783, 0.0000]
  door_corner_pt_2: [11.8875, 0.0000]
  approach:
    - {from: corridor, point: [10.4783, 0.0000, 0]}
    - {from: room_7, point: [11.8875, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [14.4955, -3.1590]
  door_corner_pt_2: [14.4955, -2.0601]
  approach:
    - {from: room_7, point: [14.4955, -3.1590, 0]}
    - {from: room_8, point: [14.4955, -2.0601, 0]}
- name: d9
  door_corner_pt_1: [16.4633, 0.0000]
  door_corner_pt_2: [17.2735, 0.0000]
  approach:
    - {from: corridor, point: [16.4633, 0.0000, 0]}
    - {from: room_8, point: [17.2735, 0.0000, 0]}
