- name: d0
  door_corner_pt_1: [1.3894, 1.8000]
  door_corner_pt_2: [2.7322, 1.8000]
  approach:
    - {from: corridor, point: [1.3894, 1.8000, 0]}
    - {from: room_1, point: [2.7322, 1.8000, 0]}
- name: d1
  door_corner_pt_1: [8.0699, 1.8000]
  door_corner_pt_2: [8.9025, 1.8000]
  approach:
    - {from: corridor, point: [8.0699, 1.8000, 0]}
    - {from: room_2, point: [8.9025, 1.8000, 0]}
- name: d2
  door_corner_pt_1: [10.8331, 2.9953]
  door_corner_pt_2: [10.8331, 3.8911]
  approach:
    - {from: room_2, point: [10.8331, 2.9953, 0]}
    - {from: room_3, point: [10.8331, 3.8911, 0]}
- name: d3
  door_corner_pt_1: [0.9983, 0.0000]
  door_corner_pt_2: [1.9278, 0.0000]
  approach:
    - {from: corridor, point: [0.9983, 0.0000, 0]}
    - {from: room_4, point: [1.9278, 0.0000, 0]}
- name: d4
  door_corner_pt_1: [4.5289, 0.0000]
  door_corner_pt_2: [5.4544, 0.0000]
  approach:
    - {from: corridor, point: [4.5289, 0.0000, 0]}
    - {from: room_5, point: [5.4544, 0.0000, 0]}
- name: d5
  door_corner_pt_1: [7.5488, 0.0000]
  door_corner_pt_2: [8.4281, 0.0000]
  approach:
    - {from: corridor, point: [7.5488, 0.0000, 0]}
    - {from: room_6, point: [8.4281, 0.0000, 0]}
- name: d6
  door_corner_pt_1: [12.7930, 0.0000]
  door_corner_pt_2: [13.7787, 0.0000]
  approach:
    - {from: corridor, point: [12.7930, 0.0000, 0]}
    - {from: room_7, point: [13.7787, 0.0000, 0]}
