- name: d0
  door_corner_pt_1: [2.1459, 2.0000]
  door_corner_pt_2: [3.1753, 2.0000]
  approach:
    - {from: corridor, point: [2.1459, 2.0000, 0]}
    - {from: room_1, point: [3.1753, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [4.5259, 3.8912]
  door_corner_pt_2: [4.5259, 4.7585]
  approach:
    - {from: room_1, point: [4.5259, 3.8912, 0]}
    - {from: room_2, point: [4.5259, 4.7585, 0]}
- name: d2
  door_corner_pt_1: [5.1201, 2.0000]
  door_corner_pt_2: [6.5583, 2.0000]
  approach:
    - {from: corridor, point: [5.1201, 2.0000, 0]}
    - {from: room_2, point: [6.5583, 2.0000, 0]}
- name: d3
  door_corner_pt_1: [7.7607, 3.6927]
  door_corner_pt_2: [7.7607, 4.5690]
  approach:
    - {from: room_2, point: [7.7607, 3.6927, 0]}
    - {from: room_3, point: [7.7607, 4.5690, 0]}
- name: d4
  door_corner_pt_1: [9.1545, 2.0000]
  door_corner_pt_2: [10.1861, 2.0000]
  approach:
    - {from: corridor, point: [9.1545, 2.0000, 0]}
    - {from: room_3, point: [10.1861, 2.0000, 0]}
- name: d5
  door_corner_pt_1: [12.6983, 2.0000]
  door_corner_pt_2: [13.6067, 2.0000]
  approach:
    - {from: corridor, point: [12.6983, 2.0000, 0]}
    - {from: room_4, point: [13.6067, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [16.1945, 5.2022]
  door_corner_pt_2: [16.1945, 6.1693]
  approach:
    - {from: room_4, point: [16.1945, 5.2022, 0]}
    - {from: room_5, point: [16.1945, 6.1693, 0]}
- name: d7
  door_corner_pt_1: [22.8287, 2.0000]
  door_corner_pt_2: [23.8999, 2.0000]
  approach:
    - {from: corridor, point: [22.8287, 2.0000, 0]}
    - {from: room_6, point: [23.8999, 2.0000, 0]}
- name: d8
  door_corner_pt_1: [24.8101, 5.0249]
  door_corner_pt_2: [24.8101, 6.0459]
  approach:
    - {from: room_6, point: [24.8101, 5.0249, 0]}
    - {from: room_7, point: [24.8101, 6.0459, 0]}
- name: d9
  door_corner_pt_1: [1.7600, 0.0000]
  door_corner_pt_2: [2.7021, 0.0000]
  approach:
    - {from: corridor, point: [1.7600, 0.0000, 0]}
    - {from: room_8, point: [2.7021, 0.0000, 0]}
- name: d10
  door_corner_pt_1: [5.9258, -1.4394]
  door_corner_pt_2: [5.9258, -0.5505]
  approach:
    - {from: room_8, point: [5.9258, -1.4394, 0]}
    - {from: room_9, point: [5.9258, -0.5505, 0]}
- name: d11
  door_corner_pt_1: [11.0595, -2.0528]
  door_corner_pt_2: [11.0595, -1.1585]
  approach:
    - {from: room_9, point: [11.0595, -2.0528, 0]}
    - {from: room_10, point: [11.0595, -1.1585, 0]}
- name: d12
  door_corner_pt_1: [12.6872, 0.0000]
  door_corner_pt_2: [13.7160, 0.0000]
  approach:
    - {from: corridor, point: [12.6872, 0.0000, 0]}
    - {from: room_10, point: [13.7160, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [18.4293, 0.0000]
  door_corner_pt_2: [19.3459, 0.0000]
  approach:
    - {from: corridor, point: [18.4293, 0.0000, 0]}
    - {from: room_11, point: [19.3459, 0.0000, 0]}
- name: d14
  door_corner_pt_1: [21.2697, 0.0000]
  door_corner_pt_2: [22.2624, 0.0000]
  approach:
    - {from: corridor, point: [21.2697, 0.0000, 0]}
    - {from: room_12, point: [22.2624, 0.0000, 0]}
- name: d15
  door_corner_pt_1: [27.3576, 0.0000]
  door_corner_pt_2: [28.4417, 0.0000]
  approach:
    - {from: corridor, point: [27.3576, 0.0000, 0]}
    - {from: room_13, point: [28.4417, 0.0000, 0]}
