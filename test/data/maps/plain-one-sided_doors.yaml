- name: d0
  door_corner_pt_1: [1.0947, 1.8000]
  door_corner_pt_2: [2.0868, 1.8000]
  approach:
    - {from: corridor, point: [1.0947, 1.8000, 0]}
    - {from: room_1, point: [2.0868, 1.8000, 0]}
- name: d1
  door_corner_pt_1: [4.2757, 4.2561]
  door_corner_pt_2: [4.2757, 5.0719]
  approach:
    - {from: room_1, point: [4.2757, 4.2561, 0]}
    - {from: room_2, point: [4.2757, 5.0719, 0]}
- name: d2
  door_corner_pt_1: [7.4652, 2.4639]
  door_corner_pt_2: [7.4652, 3.3629]
  approach:
    - {from: room_2, point: [7.4652, 2.4639, 0]}
    - {from: room_3, point: [7.4652, 3.3629, 0]}
- name: d3
  door_corner_pt_1: [14.0517, 1.8000]
  door_corner_pt_2: [14.8919, 1.8000]
  approach:
    - {from: corridor, point: [14.0517, 1.8000, 0]}
    - {from: room_4, point: [14.8919, 1.8000, 0]}
- name: d4
  door_corner_pt_1: [16.5848, 1.8000]
  door_corner_pt_2: [17.6603, 1.8000]
  approach:
    - {from: corridor, point: [16.5848, 1.8000, 0]}
    - {from: room_5, point: [17.6603, 1.8000, 0]}
- name: d5
  door_corner_pt_1: [20.3817, 1.8000]
  door_corner_pt_2: [21.3665, 1.8000]
  approach:
    - {from: corridor, point: [20.3817, 1.8000, 0]}
    - {from: room_6, point: [21.3665, 1.8000, 0]}
- name: d6
  door_corner_pt_1: [24.0904, 1.8000]
  door_corner_pt_2: [25.1143, 1.8000]
  approach:
    - {from: corridor, point: [24.0904, 1.8000, 0]}
    - {from: room_7, point: [25.1143, 1.8000, 0]}
- name: d7
  door_corner_pt_1: [31.8000, 4.2787]
  door_corner_pt_2: [31.8000, 5.2079]
  approach:
    - {from: corridor, point: [31.8000, 4.2787, 0]}
    - {from: room_8, point: [31.8000, 5.2079, 0]}
- name: d8
  door_corner_pt_1: [31.8000, 8.0772]
  door_corner_pt_2: [31.8000, 9.1725]
  approach:
    - {from: corridor, point: [31.8000, 8.0772, 0]}
    - {from: room_9, point: [31.8000, 9.1725, 0]}
- name: d9
  door_corner_pt_1: [31.8000, 12.1422]
  door_corner_pt_2: [31.8000, 12.9542]
  approach:
    - {from: corridor, point: [31.8000, 12.1422, 0]}
    - {from: room_10, point: [31.8000, 12.9542, 0]}
