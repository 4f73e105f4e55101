- name: d0
  door_corner_pt_1: [1.9273, 2.0000]
  door_corner_pt_2: [3.4058, 2.0000]
  approach:
    - {from: corridor, point: [1.9273, 2.0000, 0]}
    - {from: room_1, point: [3.4058, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [6.9879, 2.0000]
  door_corner_pt_2: [7.9740, 2.0000]
  approach:
    - {from: corridor, point: [6.9879, 2.0000, 0]}
    - {from: room_2, point: [7.9740, 2.0000, 0]}
- name: d2
  door_corner_pt_1: [9.9679, 2.0000]
  door_corner_pt_2: [11.1822, 2.0000]
  approach:
    - {from: corridor, point: [9.9679, 2.0000, 0]}
    - {from: room_3, point: [11.1822, 2.0000, 0]}
- name: d3
  door_corner_pt_1: [13.7736, 2.0000]
  door_corner_pt_2: [14.7354, 2.0000]
  approach:
    - {from: corridor, point: [13.7736, 2.0000, 0]}
    - {from: room_4, point: [14.7354, 2.0000, 0]}
- name: d4
  door_corner_pt_1: [17.0342, 2.0000]
  door_corner_pt_2: [17.9972, 2.0000]
  approach:
    - {from: corridor, point: [17.0342, 2.0000, 0]}
    - {from: room_5, point: [17.9972, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [23.3146, 2.0000]
  door_corner_pt_2: [24.3182, 2.0000]
  approach:
    - {from: corridor, point: [23.3146, 2.0000, 0]}
    - {from: room_6, point: [24.3182, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [28.4341, 2.0000]
  door_corner_pt_2: [29.2729, 2.0000]
  approach:
    - {from: corridor, point: [28.4341, 2.0000, 0]}
    - {from: room_7, point: [29.2729, 2.0000, 0]}
- name: d7
  door_corner_pt_1: [0.8804, 0.0000]
  door_corner_pt_2: [1.8329, 0.0000]
  approach:
    - {from: corridor, point: [0.8804, 0.0000, 0]}
    - {from: room_8, point: [1.8329, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [4.9309, 0.0000]
  door_corner_pt_2: [5.7504, 0.0000]
  approach:
    - {from: corridor, point: [4.9309, 0.0000, 0]}
    - {from: room_9, point: [5.7504, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [9.3829, 0.0000]
  door_corner_pt_2: [10.1875, 0.0000]
  approach:
    - {from: corridor, point: [9.3829, 0.0000, 0]}
    - {from: room_10, point: [10.1875, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [13.3581, 0.0000]
  door_corner_pt_2: [14.3603, 0.0000]
  approach:
    - {from: corridor, point: [13.3581, 0.0000, 0]}
    - {from: room_11, point: [14.3603, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [15.5601, 0.0000]
  door_corner_pt_2: [16.6133, 0.0000]
  approach:
    - {from: corridor, point: [15.5601, 0.0000, 0]}
    - {from: room_12, point: [16.6133, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [20.9819, 0.0000]
  door_corner_pt_2: [21.9584, 0.0000]
  approach:
    - {from: corridor, point: [20.9819, 0.0000, 0]}
    - {from: room_13, point: [21.9584, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [24.5185, 0.0000]
  door_corner_pt_2: [25.4679, 0.0000]
  approach:
    - {from: corridor, point: [24.5185, 0.0000, 0]}
    - {from: room_14, point: [25.4679, 0.0000, 0]}
- name: d14
  door_corner_pt_1: [26.5967, -1.5721]
  door_corner_pt_2: [26.5967, -0.4781]
  approach:
    - {from: room_14, point: [26.5967, -1.5721, 0]}
    - {from: room_15, point: [26.5967, -0.4781, 0]}
