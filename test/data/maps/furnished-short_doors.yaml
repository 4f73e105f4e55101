- name: d0
  door_corner_pt_1: [1.6867, 1.8000]
  door_corner_pt_2: [2.5396, 1.8000]
  approach:
    - {from: corridor, point: [1.6867, 1.8000, 0]}
    - {from: room_1, point: [2.5396, 1.8000, 0]}
- name: d1
  door_corner_pt_1: [4.0213, 1.8000]
  door_corner_pt_2: [5.4328, 1.8000]
  approach:
    - {from: corridor, point: [4.0213, 1.8000, 0]}
    - {from: room_2, point: [5.4328, 1.8000, 0]}
- name: d2
  door_corner_pt_1: [7.9693, 3.4506]
  door_corner_pt_2: [7.9693, 4.3360]
  approach:
    - {from: room_2, point: [7.9693, 3.4506, 0]}
    - {from: room_3, point: [7.9693, 4.3360, 0]}
- name: d3
  door_corner_pt_1: [9.6321, 1.8000]
  door_corner_pt_2: [10.7012, 1.8000]
  approach:
    - {from: corridor, point: [9.6321, 1.8000, 0]}
    - {from: room_3, point: [10.7012, 1.8000, 0]}
- name: d4
  door_corner_pt_1: [14.8806, 1.8000]
  door_corner_pt_2: [15.9789, 1.8000]
  approach:
    - {from: corridor, point: [14.8806, 1.8000, 0]}
    - {from: room_4, point: [15.9789, 1.8000, 0]}
- name: d5
  door_corner_pt_1: [2.4447, 0.0000]
  door_corner_pt_2: [3.3791, 0.0000]
  approach:
    - {from: corridor, point: [2.4447, 0.0000, 0]}
    - {from: room_5, point: [3.3791, 0.0000, 0]}
- name: d6
  door_corner_pt_1: [6.3116, 0.0000]
  door_corner_pt_2: [7.2930, 0.0000]
  approach:
    - {from: corridor, point: [6.3116, 0.0000, 0]}
    - {from: room_6, point: [7.2930, 0.0000, 0]}
- name: d7
  door_corner_pt_1: [11.4505, 0.0000]
  door_corner_pt_2: [12.5363, 0.0000]
  approach:
    - {from: corridor, point: [11.4505, 0.0000, 0]}
    - {from: room_7, point: [12.5363, 0.0000, 0]}
