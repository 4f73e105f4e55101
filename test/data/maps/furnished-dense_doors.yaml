- name: d0
  door_corner_pt_1: [1.2162, 2.0000]
  door_corner_pt_2: [2.0589, 2.0000]
  approach:
    - {from: corridor, point: [1.2162, 2.0000, 0]}
    - {from: room_1, point: [2.0589, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [5.5018, 2.0000]
  door_corner_pt_2: [6.7668, 2.0000]
  approach:
    - {from: corridor, point: [5.5018, 2.0000, 0]}
    - {from: room_2, point: [6.7668, 2.0000, 0]}
- name: d2
  door_corner_pt_1: [12.1740, 2.0000]
  door_corner_pt_2: [13.2023, 2.0000]
  approach:
    - {from: corridor, point: [12.1740, 2.0000, 0]}
    - {from: room_3, point: [13.2023, 2.0000, 0]}
- name: d3
  door_corner_pt_1: [13.8255, 3.6341]
  door_corner_pt_2: [13.8255, 4.5723]
  approach:
    - {from: room_3, point: [13.8255, 3.6341, 0]}
    - {from: room_4, point: [13.8255, 4.5723, 0]}
- name: d4
  door_corner_pt_1: [19.4902, 2.0000]
  door_corner_pt_2: [20.3398, 2.0000]
  approach:
    - {from: corridor, point: [19.4902, 2.0000, 0]}
    - {from: room_5, point: [20.3398, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [23.8801, 2.0000]
  door_corner_pt_2: [24.8644, 2.0000]
  approach:
    - {from: corridor, point: [23.8801, 2.0000, 0]}
    - {from: room_6, point: [24.8644, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [2.2252, 0.0000]
  door_corner_pt_2: [3.0793, 0.0000]
  approach:
    - {from: corridor, point: [2.2252, 0.0000, 0]}
    - {from: room_7, point: [3.0793, 0.0000, 0]}
- name: d7
  door_corner_pt_1: [7.3377, 0.0000]
  door_corner_pt_2: [8.2860, 0.0000]
  approach:
    - {from: corridor, point: [7.3377, 0.0000, 0]}
    - {from: room_8, point: [8.2860, 0.0000, 0]}
- name: d8
  door_corner_pt_1: [10.4168, 0.0000]
  door_corner_pt_2: [11.2582, 0.0000]
  approach:
    - {from: corridor, point: [10.4168, 0.0000, 0]}
    - {from: room_9, point: [11.2582, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [15.4314, 0.0000]
  door_corner_pt_2: [16.2328, 0.0000]
  approach:
    - {from: corridor, point: [15.4314, 0.0000, 0]}
    - {from: room_10, point: [16.2328, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [17.8202, 0.0000]
  door_corner_pt_2: [19.1769, 0.0000]
  approach:
    - {from: corridor, point: [17.8202, 0.0000, 0]}
    - {from: room_11, point: [19.1769, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [20.4944, -2.4473]
  door_corner_pt_2: [20.4944, -1.6309]
  approach:
    - {from: room_11, point: [20.4944, -2.4473, 0]}
    - {from: room_12, point: [20.4944, -1.6309, 0]}
- name: d12
  door_corner_pt_1: [22.0635, 0.0000]
  door_corner_pt_2: [23.0027, 0.0000]
  approach:
    - {from: corridor, point: [22.0635, 0.0000, 0]}
    - {from: room_12, point: [23.0027, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [27.7833, 0.0000]
  door_corner_pt_2: [28.8073, 0.0000]
  approach:
    - {from: corridor, point: [27.7833, 0.0000, 0]}
    - {from: room_13, point: [28.8073, 0.0000, 0]}
