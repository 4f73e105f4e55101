- name: d0
  door_corner_pt_1: [0.5868, 2.0000]
  door_corner_pt_2: [1.4273, 2.0000]
  approach:
    - {from: corridor, point: [0.5868, 2.0000, 0]}
    - {from: room_1, point: [1.4273, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [5.3334, 2.0000]
  door_corner_pt_2: [6.2908, 2.0000]
  approach:
    - {from: corridor, point: [5.3334, 2.0000, 0]}
    - {from: room_2, point: [6.2908, 2.0000, 0]}
- name: d2
  door_corner_pt_1: [8.7044, 3.8925]
  door_corner_pt_2: [8.7044, 4.9424]
  approach:
    - {from: room_2, point: [8.7044, 3.8925, 0]}
    - {from: room_3, point: [8.7044, 4.9424, 0]}
- name: d3
  door_corner_pt_1: [9.5599, 2.0000]
  door_corner_pt_2: [10.4182, 2.0000]
  approach:
    - {from: corridor, point: [9.5599, 2.0000, 0]}
    - {from: room_3, point: [10.4182, 2.0000, 0]}
- name: d4
  door_corner_pt_1: [15.1101, 2.0000]
  door_corner_pt_2: [16.0133, 2.0000]
  approach:
    - {from: corridor, point: [15.1101, 2.0000, 0]}
    - {from: room_4, point: [16.0133, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [19.3194, 3.3376]
  door_corner_pt_2: [19.3194, 4.1754]
  approach:
    - {from: room_4, point: [19.3194, 3.3376, 0]}
    - {from: room_5, point: [19.3194, 4.1754, 0]}
- name: d6
  door_corner_pt_1: [20.0399, 2.0000]
  door_corner_pt_2: [21.4846, 2.0000]
  approach:
    - {from: corridor, point: [20.0399, 2.0000, 0]}
    - {from: room_5, point: [21.4846, 2.0000, 0]}
- name: d7
  door_corner_pt_1: [25.9092, 2.0000]
  door_corner_pt_2: [26.8608, 2.0000]
  approach:
    - {from: corridor, point: [25.9092, 2.0000, 0]}
    - {from: room_6, point: [26.8608, 2.0000, 0]}
- name: d8
  door_corner_pt_1: [28.2997, 2.0000]
  door_corner_pt_2: [29.3186, 2.0000]
  approach:
    - {from: corridor, point: [28.2997, 2.0000, 0]}
    - {from: room_7, point: [29.3186, 2.0000, 0]}
- name: d9
  door_corner_pt_1: [1.0086, 0.0000]
  door_corner_pt_2: [2.0984, 0.0000]
  approach:
    - {from: corridor, point: [1.0086, 0.0000, 0]}
    - {from: room_8, point: [2.0984, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [3.5458, -3.2167]
  door_corner_pt_2: [3.5458, -2.1876]
  approach:
    - {from: room_8, point: [3.5458, -3.2167, 0]}
    - {from: room_9, point: [3.5458, -2.1876, 0]}
- name: d11
  door_corner_pt_1: [4.1824, 0.0000]
  door_corner_pt_2: [5.1313, 0.0000]
  approach:
    - {from: corridor, point: [4.1824, 0.0000, 0]}
    - {from: room_9, point: [5.1313, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [6.9423, -2.4984]
  door_corner_pt_2: [6.9423, -1.6023]
  approach:
    - {from: room_9, point: [6.9423, -2.4984, 0]}
    - {from: room_10, point: [6.9423, -1.6023, 0]}
- name: d13
  door_corner_pt_1: [8.1823, 0.0000]
  door_corner_pt_2: [9.0715, 0.0000]
  approach:
    - {from: corridor, point: [8.1823, 0.0000, 0]}
    - {from: room_10, point: [9.0715, 0.0000, 0]}
- name: d14
  door_corner_pt_1: [10.4337, -3.1630]
  door_corner_pt_2: [10.4337, -2.3299]
  approach:
    - {from: room_10, point: [10.4337, -3.1630, 0]}
    - {from: room_11, point: [10.4337, -2.3299, 0]}
- name: d15
  door_corner_pt_1: [13.8539, 0.0000]
  door_corner_pt_2: [14.8729, 0.0000]
  approach:
    - {from: corridor, point: [13.8539, 0.0000, 0]}
    - {from: room_11, point: [14.8729, 0.0000, 0]}
- name: d16
  door_corner_pt_1: [15.7590, -2.4962]
  door_corner_pt_2: [15.7590, -1.4710]
  approach:
    - {from: room_11, point: [15.7590, -2.4962, 0]}
    - {from: room_12, point: [15.7590, -1.4710, 0]}
- name: d17
  door_corner_pt_1: [22.3701, 0.0000]
  door_corner_pt_2: [23.2581, 0.0000]
  approach:
    - {from: corridor, point: [22.3701, 0.0000, 0]}
    - {from: room_13, point: [23.2581, 0.0000, 0]}
- name: d18
  door_corner_pt_1: [24.9377, 0.0000]
  door_corner_pt_2: [25.8397, 0.0000]
  approach:
    - {from: corridor, point: [24.9377, 0.0000, 0]}
    - {from: room_14, point: [25.8397, 0.0000, 0]}
- name: d19
  door_corner_pt_1: [27.9886, 0.0000]
  door_corner_pt_2: [28.8769, 0.0000]
  approach:
    - {from: corridor, point: [27.9886, 0.0000, 0]}
    - {from: room_15, point: [28.8769, 0.0000, 0]}
