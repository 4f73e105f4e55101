- name: d0
  door_corner_pt_1: [3.1209, 2.4000]
  door_corner_pt_2: [4.2137, 2.4000]
  approach:
    - {from: corridor, point: [3.1209, 2.4000, 0]}
    - {from: room_1, point: [4.2137, 2.4000, 0]}
- name: d1
  door_corner_pt_1: [7.4581, 2.4000]
  door_corner_pt_2: [8.6636, 2.4000]
  approach:
    - {from: corridor, point: [7.4581, 2.4000, 0]}
    - {from: room_2, point: [8.6636, 2.4000, 0]}
- name: d2
  door_corner_pt_1: [9.3127, 6.0351]
  door_corner_pt_2: [9.3127, 6.9954]
  approach:
    - {from: room_2, point: [9.3127, 6.0351, 0]}
    - {from: room_3, point: [9.3127, 6.9954, 0]}
- name: d3
  door_corner_pt_1: [10.4430, 2.4000]
  door_corner_pt_2: [11.7832, 2.4000]
  approach:
    - {from: corridor, point: [10.4430, 2.4000, 0]}
    - {from: room_3, point: [11.7832, 2.4000, 0]}
- name: d4
  door_corner_pt_1: [13.3904, 2.4000]
  door_corner_pt_2: [14.3667, 2.4000]
  approach:
    - {from: corridor, point: [13.3904, 2.4000, 0]}
    - {from: room_4, point: [14.3667, 2.4000, 0]}
- name: d5
  door_corner_pt_1: [16.8853, 3.1009]
  door_corner_pt_2: [16.8853, 4.1027]
  approach:
    - {from: room_4, point: [16.8853, 3.1009, 0]}
    - {from: room_5, point: [16.8853, 4.1027, 0]}
- name: d6
  door_corner_pt_1: [17.7300, 2.4000]
  door_corner_pt_2: [18.5816, 2.4000]
  approach:
    - {from: corridor, point: [17.7300, 2.4000, 0]}
    - {from: room_5, point: [18.5816, 2.4000, 0]}
- name: d7
  door_corner_pt_1: [20.1533, 4.4556]
  door_corner_pt_2: [20.1533, 5.3585]
  approach:
    - {from: room_5, point: [20.1533, 4.4556, 0]}
    - {from: room_6, point: [20.1533, 5.3585, 0]}
- name: d8
  door_corner_pt_1: [1.0860, 0.0000]
  door_corner_pt_2: [2.1467, 0.0000]
  approach:
    - {from: corridor, point: [1.0860, 0.0000, 0]}
    - {from: room_7, point: [2.1467, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [6.1236, 0.0000]
  door_corner_pt_2: [7.1850, 0.0000]
  approach:
    - {from: corridor, point: [6.1236, 0.0000, 0]}
    - {from: room_8, point: [7.1850, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [9.2079, 0.0000]
  door_corner_pt_2: [10.3072, 0.0000]
  approach:
    - {from: corridor, point: [9.2079, 0.0000, 0]}
    - {from: room_9, point: [10.3072, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [11.7970, -5.0179]
  door_corner_pt_2: [11.7970, -4.1034]
  approach:
    - {from: room_9, point: [11.7970, -5.0179, 0]}
    - {from: room_10, point: [11.7970, -4.1034, 0]}
- name: d12
  door_corner_pt_1: [13.2886, 0.0000]
  door_corner_pt_2: [14.2280, 0.0000]
  approach:
    - {from: corridor, point: [13.2886, 0.0000, 0]}
    - {from: room_10, point: [14.2280, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [14.6801, -4.2730]
  door_corner_pt_2: [14.6801, -3.3504]
  approach:
    - {from: room_10, point: [14.6801, -4.2730, 0]}
    - {from: room_11, point: [14.6801, -3.3504, 0]}
- name: d14
  door_corner_pt_1: [16.7222, 0.0000]
  door_corner_pt_2: [17.6142, 0.0000]
  approach:
    - {from: corridor, point: [16.7222, 0.0000, 0]}
    - {from: room_11, point: [17.6142, 0.0000, 0]}
- name: d15
  door_corner_pt_1: [21.3059, 0.0000]
  door_corner_pt_2: [22.5132, 0.0000]
  approach:
    - {from: corridor, point: [21.3059, 0.0000, 0]}
    - {from: room_12, point: [22.5132, 0.0000, 0]}
- name: d16
  door_corner_pt_1: [0.0000, 0.7599]
  door_corner_pt_2: [0.0000, 2.0215]
  approach:
    - {from: corridor, point: [0.0000, 0.7599, 0]}
    - {from: hall, point: [0.0000, 2.0215, 0]}
