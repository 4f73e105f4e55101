- name: d0
  door_corner_pt_1: [1.5354, 2.2000]
  door_corner_pt_2: [2.6093, 2.2000]
  approach:
    - {from: corridor, point: [1.5354, 2.2000, 0]}
    - {from: room_1, point: [2.6093, 2.2000, 0]}
- name: d1
  door_corner_pt_1: [5.6162, 2.2000]
  door_corner_pt_2: [6.4284, 2.2000]
  approach:
    - {from: corridor, point: [5.6162, 2.2000, 0]}
    - {from: room_2, point: [6.4284, 2.2000, 0]}
- name: d2
  door_corner_pt_1: [10.7095, 2.2000]
  door_corner_pt_2: [11.6473, 2.2000]
  approach:
    - {from: corridor, point: [10.7095, 2.2000, 0]}
    - {from: room_3, point: [11.6473, 2.2000, 0]}
- name: d3
  door_corner_pt_1: [12.4714, 2.9756]
  door_corner_pt_2: [12.4714, 3.7956]
  approach:
    - {from: room_3, point: [12.4714, 2.9756, 0]}
    - {from: room_4, point: [12.4714, 3.7956, 0]}
- name: d4
  door_corner_pt_1: [13.0668, 2.2000]
  door_corner_pt_2: [14.0442, 2.2000]
  approach:
    - {from: corridor, point: [13.0668, 2.2000, 0]}
    - {from: room_4, point: [14.0442, 2.2000, 0]}
- name: d5
  door_corner_pt_1: [19.6055, 2.2000]
  door_corner_pt_2: [20.7017, 2.2000]
  approach:
    - {from: corridor, point: [19.6055, 2.2000, 0]}
    - {from: room_5, point: [20.7017, 2.2000, 0]}
- name: d6
  door_corner_pt_1: [27.2723, 2.2000]
  door_corner_pt_2: [28.2874, 2.2000]
  approach:
    - {from: corridor, point: [27.2723, 2.2000, 0]}
    - {from: room_6, point: [28.2874, 2.2000, 0]}
- name: d7
  door_corner_pt_1: [30.5071, 2.2000]
  door_corner_pt_2: [31.4936, 2.2000]
  approach:
    - {from: corridor, point: [30.5071, 2.2000, 0]}
    - {from: room_7, point: [31.4936, 2.2000, 0]}
- name: d8
  door_corner_pt_1: [36.3931, 2.2000]
  door_corner_pt_2: [37.4904, 2.2000]
  approach:
    - {from: corridor, point: [36.3931, 2.2000, 0]}
    - {from: room_8, point: [37.4904, 2.2000, 0]}
- name: d9
  door_corner_pt_1: [40.7927, 2.2000]
  door_corner_pt_2: [41.8373, 2.2000]
  approach:
    - {from: corridor, point: [40.7927, 2.2000, 0]}
    - {from: room_9, point: [41.8373, 2.2000, 0]}
- name: d10
  door_corner_pt_1: [43.9491, 4.2277]
  door_corner_pt_2: [43.9491, 5.1395]
  approach:
    - {from: room_9, point: [43.9491, 4.2277, 0]}
    - {from: room_10, point: [43.9491, 5.1395, 0]}
- name: d11
  door_corner_pt_1: [45.2067, 2.2000]
  door_corner_pt_2: [46.0573, 2.2000]
  approach:
    - {from: corridor, point: [45.2067, 2.2000, 0]}
    - {from: room_10, point: [46.0573, 2.2000, 0]}
- name: d12
  door_corner_pt_1: [2.2516, 0.0000]
  door_corner_pt_2: [3.1565, 0.0000]
  approach:
    - {from: corridor, point: [2.2516, 0.0000, 0]}
    - {from: room_11, point: [3.1565, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [8.9455, 0.0000]
  door_corner_pt_2: [9.8384, 0.0000]
  approach:
    - {from: corridor, point: [8.9455, 0.0000, 0]}
    - {from: room_12, point: [9.8384, 0.0000, 0]}
- name: d14
  door_corner_pt_1: [13.1193, 0.0000]
  door_corner_pt_2: [14.5813, 0.0000]
  approach:
    - {from: corridor, point: [13.1193, 0.0000, 0]}
    - {from: room_13, point: [14.5813, 0.0000, 0]}
- name: d15
  door_corner_pt_1: [17.7676, 0.0000]
  door_corner_pt_2: [18.6177, 0.0000]
  approach:
    - {from: corridor, point: [17.7676, 0.0000, 0]}
    - {from: room_14, point: [18.6177, 0.0000, 0]}
- name: d16
  door_corner_pt_1: [23.0809, 0.0000]
  door_corner_pt_2: [24.1141, 0.0000]
  approach:
    - {from: corridor, point: [23.0809, 0.0000, 0]}
    - {from: room_15, point: [24.1141, 0.0000, 0]}
- name: d17
  door_corner_pt_1: [24.6201, -4.5361]
  door_corner_pt_2: [24.6201, -3.7156]
  approach:
    - {from: room_15, point: [24.6201, -4.5361, 0]}
    - {from: room_16, point: [24.6201, -3.7156, 0]}
- name: d18
  door_corner_pt_1: [25.7758, 0.0000]
  door_corner_pt_2: [26.7550, 0.0000]
  approach:
    - {from: corridor, point: [25.7758, 0.0000, 0]}
    - {from: room_16, point: [26.7550, 0.0000, 0]}
- name: d19
  door_corner_pt_1: [28.1687, 0.0000]
  door_corner_pt_2: [29.0603, 0.0000]
  approach:
    - {from: corridor, point: [28.1687, 0.0000, 0]}
    - {from: room_17, point: [29.0603, 0.0000, 0]}
- name: d20
  door_corner_pt_1: [30.8313, -1.9818]
  door_corner_pt_2: [30.8313, -1.1143]
  approach:
    - {from: room_17, point: [30.8313, -1.9818, 0]}
    - {from: room_18, point: [30.8313, -1.1143, 0]}
- name: d21
  door_corner_pt_1: [33.7597, -3.3311]
  door_corner_pt_2: [33.7597, -2.4273]
  approach:
    - {from: room_18, point: [33.7597, -3.3311, 0]}
    - {from: room_19, point: [33.7597, -2.4273, 0]}
- name: d22
  door_corner_pt_1: [36.9922, -4.2063]
  door_corner_pt_2: [36.9922, -3.3453]
  approach:
    - {from: room_19, point: [36.9922, -4.2063, 0]}
    - {from: room_20, point: [36.9922, -3.3453, 0]}
- name: d23
  door_corner_pt_1: [41.9247, 0.0000]
  door_corner_pt_2: [42.8459, 0.0000]
  approach:
    - {from: corridor, point: [41.9247, 0.0000, 0]}
    - {from: room_21, point: [42.8459, 0.0000, 0]}
- name: d24
  door_corner_pt_1: [45.5092, -2.9653]
  door_corner_pt_2: [45.5092, -1.9432]
  approach:
    - {from: room_21, point: [45.5092, -2.9653, 0]}
    - {from: room_22, point: [45.5092, -1.9432, 0]}
- name: d25
  door_corner_pt_1: [46.1472, 0.0000]
  door_corner_pt_2: [47.3671, 0.0000]
  approach:
    - {from: corridor, point: [46.1472, 0.0000, 0]}
    - {from: room_22, point: [47.3671, 0.0000, 0]}
