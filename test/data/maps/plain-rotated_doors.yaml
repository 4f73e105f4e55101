- name: d0
  door_corner_pt_1: [0.2712, 2.1743]
  door_corner_pt_2: [1.2664, 2.4786]
  approach:
    - {from: corridor, point: [0.2712, 2.1743, 0]}
    - {from: room_1, point: [1.2664, 2.4786, 0]}
- name: d1
  door_corner_pt_1: [2.4493, 6.2800]
  door_corner_pt_2: [2.1548, 7.2434]
  approach:
    - {from: room_1, point: [2.4493, 6.2800, 0]}
    - {from: room_2, point: [2.1548, 7.2434, 0]}
- name: d2
  door_corner_pt_1: [4.3620, 3.4250]
  door_corner_pt_2: [5.1740, 3.6732]
  approach:
    - {from: corridor, point: [4.3620, 3.4250, 0]}
    - {from: room_2, point: [5.1740, 3.6732, 0]}
- name: d3
  door_corner_pt_1: [7.6127, 4.4188]
  door_corner_pt_2: [8.5387, 4.7019]
  approach:
    - {from: corridor, point: [7.6127, 4.4188, 0]}
    - {from: room_3, point: [8.5387, 4.7019, 0]}
- name: d4
  door_corner_pt_1: [12.4586, 5.9004]
  door_corner_pt_2: [13.3423, 6.1705]
  approach:
    - {from: corridor, point: [12.4586, 5.9004, 0]}
    - {from: room_4, point: [13.3423, 6.1705, 0]}
- name: d5
  door_corner_pt_1: [13.9817, 8.9315]
  door_corner_pt_2: [13.6838, 9.9060]
  approach:
    - {from: room_4, point: [13.9817, 8.9315, 0]}
    - {from: room_5, point: [13.6838, 9.9060, 0]}
- name: d6
  door_corner_pt_1: [16.5801, 10.2463]
  door_corner_pt_2: [16.2608, 11.2910]
  approach:
    - {from: room_5, point: [16.5801, 10.2463, 0]}
    - {from: room_6, point: [16.2608, 11.2910, 0]}
- name: d7
  door_corner_pt_1: [19.6115, 8.0872]
  door_corner_pt_2: [20.9373, 8.4926]
  approach:
    - {from: corridor, point: [19.6115, 8.0872, 0]}
    - {from: room_6, point: [20.9373, 8.4926, 0]}
- name: d8
  door_corner_pt_1: [2.5725, 0.7865]
  door_corner_pt_2: [3.4877, 1.0663]
  approach:
    - {from: corridor, point: [2.5725, 0.7865, 0]}
    - {from: room_7, point: [3.4877, 1.0663, 0]}
- name: d9
  door_corner_pt_1: [6.9977, 2.1394]
  door_corner_pt_2: [7.8543, 2.4013]
  approach:
    - {from: corridor, point: [6.9977, 2.1394, 0]}
    - {from: room_8, point: [7.8543, 2.4013, 0]}
- name: d10
  door_corner_pt_1: [10.2062, -0.2127]
  door_corner_pt_2: [9.9550, 0.6088]
  approach:
    - {from: room_8, point: [10.2062, -0.2127, 0]}
    - {from: room_9, point: [9.9550, 0.6088, 0]}
- name: d11
  door_corner_pt_1: [10.4746, 3.2024]
  door_corner_pt_2: [11.4607, 3.5039]
  approach:
    - {from: corridor, point: [10.4746, 3.2024, 0]}
    - {from: room_9, point: [11.4607, 3.5039, 0]}
- name: d12
  door_corner_pt_1: [13.0279, 0.2071]
  door_corner_pt_2: [12.7277, 1.1891]
  approach:
    - {from: room_9, point: [13.0279, 0.2071, 0]}
    - {from: room_10, point: [12.7277, 1.1891, 0]}
- name: d13
  door_corner_pt_1: [15.7975, 4.8298]
  door_corner_pt_2: [16.6030, 5.0760]
  approach:
    - {from: corridor, point: [15.7975, 4.8298, 0]}
    - {from: room_10, point: [16.6030, 5.0760, 0]}
- name: d14
  door_corner_pt_1: [18.7185, 1.5214]
  door_corner_pt_2: [18.4034, 2.5518]
  approach:
    - {from: room_10, point: [18.7185, 1.5214, 0]}
    - {from: room_11, point: [18.4034, 2.5518, 0]}
- name: d15
  door_corner_pt_1: [18.1866, 5.5602]
  door_corner_pt_2: [19.1167, 5.8446]
  approach:
    - {from: corridor, point: [18.1866, 5.5602, 0]}
    - {from: room_11, point: [19.1167, 5.8446, 0]}
- name: d16
  door_corner_pt_1: [22.7831, 6.9655]
  door_corner_pt_2: [24.0299, 7.3467]
  approach:
    - {from: corridor, point: [22.7831, 6.9655, 0]}
    - {from: room_12, point: [24.0299, 7.3467, 0]}
