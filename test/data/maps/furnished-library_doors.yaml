- name: d0
  door_corner_pt_1: [2.5220, 2.2000]
  door_corner_pt_2: [3.5766, 2.2000]
  approach:
    - {from: corridor, point: [2.5220, 2.2000, 0]}
    - {from: room_1, point: [3.5766, 2.2000, 0]}
- name: d1
  door_corner_pt_1: [4.9173, 3.2950]
  door_corner_pt_2: [4.9173, 4.3074]
  approach:
    - {from: room_1, point: [4.9173, 3.2950, 0]}
    - {from: room_2, point: [4.9173, 4.3074, 0]}
- name: d2
  door_corner_pt_1: [5.7701, 2.2000]
  door_corner_pt_2: [6.5896, 2.2000]
  approach:
    - {from: corridor, point: [5.7701, 2.2000, 0]}
    - {from: room_2, point: [6.5896, 2.2000, 0]}
- name: d3
  door_corner_pt_1: [10.7314, 2.2000]
  door_corner_pt_2: [11.8292, 2.2000]
  approach:
    - {from: corridor, point: [10.7314, 2.2000, 0]}
    - {from: room_3, point: [11.8292, 2.2000, 0]}
- name: d4
  door_corner_pt_1: [13.6434, 2.2000]
  door_corner_pt_2: [14.6960, 2.2000]
  approach:
    - {from: corridor, point: [13.6434, 2.2000, 0]}
    - {from: room_4, point: [14.6960, 2.2000, 0]}
- name: d5
  door_corner_pt_1: [17.9190, 2.2000]
  door_corner_pt_2: [18.7269, 2.2000]
  approach:
    - {from: corridor, point: [17.9190, 2.2000, 0]}
    - {from: room_5, point: [18.7269, 2.2000, 0]}
- name: d6
  door_corner_pt_1: [21.5657, 2.2000]
  door_corner_pt_2: [22.5303, 2.2000]
  approach:
    - {from: corridor, point: [21.5657, 2.2000, 0]}
    - {from: room_6, point: [22.5303, 2.2000, 0]}
- name: d7
  door_corner_pt_1: [27.4817, 2.2000]
  door_corner_pt_2: [28.3510, 2.2000]
  approach:
    - {from: corridor, point: [27.4817, 2.2000, 0]}
    - {from: room_7, point: [28.3510, 2.2000, 0]}
- name: d8
  door_corner_pt_1: [1.9571, 0.0000]
  door_corner_pt_2: [2.7906, 0.0000]
  approach:
    - {from: corridor, point: [1.9571, 0.0000, 0]}
    - {from: room_8, point: [2.7906, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [6.9251, 0.0000]
  door_corner_pt_2: [7.9065, 0.0000]
  approach:
    - {from: corridor, point: [6.9251, 0.0000, 0]}
    - {from: room_9, point: [7.9065, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [12.9608, 0.0000]
  door_corner_pt_2: [14.0230, 0.0000]
  approach:
    - {from: corridor, point: [12.9608, 0.0000, 0]}
    - {from: room_10, point: [14.0230, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [15.7763, -4.4139]
  door_corner_pt_2: [15.7763, -3.5138]
  approach:
    - {from: room_10, point: [15.7763, -4.4139, 0]}
    - {from: room_11, point: [15.7763, -3.5138, 0]}
- name: d12
  door_corner_pt_1: [20.9516, -3.4077]
  door_corner_pt_2: [20.9516, -2.5321]
  approach:
    - {from: room_11, point: [20.9516, -3.4077, 0]}
    - {from: room_12, point: [20.9516, -2.5321, 0]}
- name: d13
  door_corner_pt_1: [21.6906, 0.0000]
  door_corner_pt_2: [22.6615, 0.0000]
  approach:
    - {from: corridor, point: [21.6906, 0.0000, 0]}
    - {from: room_12, point: [22.6615, 0.0000, 0]}
- name: d14
  door_corner_pt_1: [23.8559, -2.2883]
  door_corner_pt_2: [23.8559, -1.1944]
  approach:
    - {from: room_12, point: [23.8559, -2.2883, 0]}
    - {from: room_13, point: [23.8559, -1.1944, 0]}
- name: d15
  door_corner_pt_1: [25.8843, 0.0000]
  door_corner_pt_2: [26.6904, 0.0000]
  approach:
    - {from: corridor, point: [25.8843, 0.0000, 0]}
    - {from: room_13, point: [26.6904, 0.0000, 0]}
