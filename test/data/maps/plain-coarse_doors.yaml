- name: d0
  door_corner_pt_1: [1.3693, 2.0000]
  door_corner_pt_2: [2.2455, 2.0000]
  approach:
    - {from: corridor, point: [1.3693, 2.0000, 0]}
    - {from: room_1, point: [2.2455, 2.0000, 0]}
- name: d1
  door_corner_pt_1: [5.3893, 2.0000]
  door_corner_pt_2: [6.2004, 2.0000]
  approach:
    - {from: corridor, point: [5.3893, 2.0000, 0]}
    - {from: room_2, point: [6.2004, 2.0000, 0]}
- name: d2
  door_corner_pt_1: [7.8999, 3.1199]
  door_corner_pt_2: [7.8999, 3.9737]
  approach:
    - {from: room_2, point: [7.8999, 3.1199, 0]}
    - {from: room_3, point: [7.8999, 3.9737, 0]}
- name: d3
  door_corner_pt_1: [13.5283, 2.0000]
  door_corner_pt_2: [14.6043, 2.0000]
  approach:
    - {from: corridor, point: [13.5283, 2.0000, 0]}
    - {from: room_4, point: [14.6043, 2.0000, 0]}
- name: d4
  door_corner_pt_1: [15.3656, 5.6940]
  door_corner_pt_2: [15.3656, 6.6015]
  approach:
    - {from: room_4, point: [15.3656, 5.6940, 0]}
    - {from: room_5, point: [15.3656, 6.6015, 0]}
- name: d5
  door_corner_pt_1: [16.2599, 2.0000]
  door_corner_pt_2: [17.6296, 2.0000]
  approach:
    - {from: corridor, point: [16.2599, 2.0000, 0]}
    - {from: room_5, point: [17.6296, 2.0000, 0]}
- name: d6
  door_corner_pt_1: [21.3404, 2.0000]
  door_corner_pt_2: [22.2242, 2.0000]
  approach:
    - {from: corridor, point: [21.3404, 2.0000, 0]}
    - {from: room_6, point: [22.2242, 2.0000, 0]}
- name: d7
  door_corner_pt_1: [28.2444, 2.0000]
  door_corner_pt_2: [29.0808, 2.0000]
  approach:
    - {from: corridor, point: [28.2444, 2.0000, 0]}
    - {from: room_7, point: [29.0808, 2.0000, 0]}
- name: d8
  door_corner_pt_1: [0.5308, 0.0000]
  door_corner_pt_2: [1.4821, 0.0000]
  approach:
    - {from: corridor, point: [0.5308, 0.0000, 0]}
    - {from: room_8, point: [1.4821, 0.0000, 0]}
- name: d9
  door_corner_pt_1: [3.3484, -3.7611]
  door_corner_pt_2: [3.3484, -2.8864]
  approach:
    - {from: room_8, point: [3.3484, -3.7611, 0]}
    - {from: room_9, point: [3.3484, -2.8864, 0]}
- name: d10
  door_corner_pt_1: [8.8775, 0.0000]
  door_corner_pt_2: [9.9306, 0.0000]
  approach:
    - {from: corridor, point: [8.8775, 0.0000, 0]}
    - {from: room_10, point: [9.9306, 0.0000, 0]}
- name: d11
  door_corner_pt_1: [13.7447, 0.0000]
  door_corner_pt_2: [14.6044, 0.0000]
  approach:
    - {from: corridor, point: [13.7447, 0.0000, 0]}
    - {from: room_11, point: [14.6044, 0.0000, 0]}
- name: d12
  door_corner_pt_1: [18.9936, 0.0000]
  door_corner_pt_2: [20.0127, 0.0000]
  approach:
    - {from: corridor, point: [18.9936, 0.0000, 0]}
    - {from: room_12, point: [20.0127, 0.0000, 0]}
- name: d13
  door_corner_pt_1: [22.9337, 0.0000]
  door_corner_pt_2: [23.7370, 0.0000]
  approach:
    - {from: corridor, point: [22.9337, 0.0000, 0]}
    - {from: room_13, point: [23.7370, 0.0000, 0]}
- name: d14
  door_corner_pt_1: [26.0426, -2.5099]
  door_corner_pt_2: [26.0426, -1.5412]
  approach:
    - {from: room_13, point: [26.0426, -2.5099, 0]}
    - {from: room_14, point: [26.0426, -1.5412, 0]}
