- name: d0
  door_corner_pt_1: [4.1500, 2.2000]
  door_corner_pt_2: [5.0905, 2.2000]
  approach:
    - {from: corridor, point: [4.1500, 2.2000, 0]}
    - {from: room_1, point: [5.0905, 2.2000, 0]}
- name: d1
  door_corner_pt_1: [5.8296, 4.7571]
  door_corner_pt_2: [5.8296, 5.7582]
  approach:
    - {from: room_1, point: [5.8296, 4.7571, 0]}
    - {from: room_2, point: [5.8296, 5.7582, 0]}
- name: d2
  door_corner_pt_1: [7.4847, 2.2000]
  door_corner_pt_2: [8.7040, 2.2000]
  approach:
    - {from: corridor, point: [7.4847, 2.2000, 0]}
    - {from: room_2, point: [8.7040, 2.2000, 0]}
- name: d3
  door_corner_pt_1: [10.9605, 2.2000]
  door_corner_pt_2: [11.8263, 2.2000]
  approach:
    - {from: corridor, point: [10.9605, 2.2000, 0]}
    - {from: room_3, point: [11.8263, 2.2000, 0]}
- name: d4
  door_corner_pt_1: [14.7234, 2.2000]
  door_corner_pt_2: [15.5637, 2.2000]
  approach:
    - {from: corridor, point: [14.7234, 2.2000, 0]}
    - {from: room_4, point: [15.5637, 2.2000, 0]}
- name: d5
  door_corner_pt_1: [17.6734, 2.2000]
  door_corner_pt_2: [18.6534, 2.2000]
  approach:
    - {from: corridor, point: [17.6734, 2.2000, 0]}
    - {from: room_5, point: [18.6534, 2.2000, 0]}
- name: d6
  door_corner_pt_1: [20.0665, 4.6555]
  door_corner_pt_2: [20.0665, 5.6896]
  approach:
    - {from: room_5, point: [20.0665, 4.6555, 0]}
    - {from: room_6, point: [20.0665, 5.6896, 0]}
- name: d7
  door_corner_pt_1: [22.1420, 2.2000]
  door_corner_pt_2: [23.1554, 2.2000]
  approach:
    - {from: corridor, point: [22.1420, 2.2000, 0]}
    - {from: room_6, point: [23.1554, 2.2000, 0]}
- name: d8
  door_corner_pt_1: [26.7892, 2.2000]
  door_corner_pt_2: [27.6559, 2.2000]
  approach:
    - {from: corridor, point: [26.7892, 2.2000, 0]}
    - {from: room_7, point: [27.6559, 2.2000, 0]}
- name: d9
  door_corner_pt_1: [32.1854, 2.2000]
  door_corner_pt_2: [33.2084, 2.2000]
  approach:
    - {from: corridor, point: [32.1854, 2.2000, 0]}
    - {from: room_8, point: [33.2084, 2.2000, 0]}
- name: d10
  door_corner_pt_1: [36.8472, 2.2000]
  door_corner_pt_2: [37.7819, 2.2000]
  approach:
    - {from: corridor, point: [36.8472, 2.2000, 0]}
    - {from: room_9, point: [37.7819, 2.2000, 0]}
- name: d11
  door_corner_pt_1: [40.5269, 2.2000]
  door_corner_pt_2: [41.6025, 2.2000]
  approach:
    - {from: corridor, point: [40.5269, 2.2000, 0]}
    - {from: room_10, point: [41.6025, 2.2000, 0]}
- name: d12
  door_corner_pt_1: [45.1254, 2.2000]
  door_corner_pt_2: [46.1891, 2.2000]
  approach:
    - {from: corridor, point: [45.1254, 2.2000, 0]}
    - {from: room_11, point: [46.1891, 2.2000, 0]}
- name: d13
  door_corner_pt_1: [47.4856, 2.2000]
  door_corner_pt_2: [48.3060, 2.2000]
  approach:
    - {from: corridor, point: [47.4856, 2.2000, 0]}
    - {from: room_12, point: [48.3060, 2.2000, 0]}
- name: d14
  door_corner_pt_1: [49.8781, 3.3388]
  door_corner_pt_2: [49.8781, 4.3450]
  approach:
    - {from: room_12, point: [49.8781, 3.3388, 0]}
    - {from: room_13, point: [49.8781, 4.3450, 0]}
- name: d15
  door_corner_pt_1: [3.5870, 0.0000]
  door_corner_pt_2: [4.6254, 0.0000]
  approach:
    - {from: corridor, point: [3.5870, 0.0000, 0]}
    - {from: room_14, point: [4.6254, 0.0000, 0]}
- name: d16
  door_corner_pt_1: [6.6583, 0.0000]
  door_corner_pt_2: [7.5033, 0.0000]
  approach:
    - {from: corridor, point: [6.6583, 0.0000, 0]}
    - {from: room_15, point: [7.5033, 0.0000, 0]}
- name: d17
  door_corner_pt_1: [10.6137, -1.6473]
  door_corner_pt_2: [10.6137, -0.6220]
  approach:
    - {from: room_15, point: [10.6137, -1.6473, 0]}
    - {from: room_16, point: [10.6137, -0.6220, 0]}
- name: d18
  door_corner_pt_1: [17.7819, 0.0000]
  door_corner_pt_2: [18.7863, 0.0000]
  approach:
    - {from: corridor, point: [17.7819, 0.0000, 0]}
    - {from: room_17, point: [18.7863, 0.0000, 0]}
- name: d19
  door_corner_pt_1: [21.5571, 0.0000]
  door_corner_pt_2: [22.5828, 0.0000]
  approach:
    - {from: corridor, point: [21.5571, 0.0000, 0]}
    - {from: room_18, point: [22.5828, 0.0000, 0]}
- name: d20
  door_corner_pt_1: [25.4648, 0.0000]
  door_corner_pt_2: [26.3238, 0.0000]
  approach:
    - {from: corridor, point: [25.4648, 0.0000, 0]}
    - {from: room_19, point: [26.3238, 0.0000, 0]}
- name: d21
  door_corner_pt_1: [28.3396, -2.0525]
  door_corner_pt_2: [28.3396, -0.9761]
  approach:
    - {from: room_19, point: [28.3396, -2.0525, 0]}
    - {from: room_20, point: [28.3396, -0.9761, 0]}
- name: d22
  door_corner_pt_1: [30.6648, 0.0000]
  door_corner_pt_2: [31.7133, 0.0000]
  approach:
    - {from: corridor, point: [30.6648, 0.0000, 0]}
    - {from: room_20, point: [31.7133, 0.0000, 0]}
- name: d23
  door_corner_pt_1: [35.8241, 0.0000]
  door_corner_pt_2: [36.6462, 0.0000]
  approach:
    - {from: corridor, point: [35.8241, 0.0000, 0]}
    - {from: room_21, point: [36.6462, 0.0000, 0]}
- name: d24
  door_corner_pt_1: [37.4206, -2.7623]
  door_corner_pt_2: [37.4206, -1.8395]
  approach:
    - {from: room_21, point: [37.4206, -2.7623, 0]}
    - {from: room_22, point: [37.4206, -1.8395, 0]}
- name: d25
  door_corner_pt_1: [40.4871, 0.0000]
  door_corner_pt_2: [41.4279, 0.0000]
  approach:
    - {from: corridor, point: [40.4871, 0.0000, 0]}
    - {from: room_22, point: [41.4279, 0.0000, 0]}
- name: d26
  door_corner_pt_1: [41.8889, -2.4968]
  door_corner_pt_2: [41.8889, -1.4324]
  approach:
    - {from: room_22, point: [41.8889, -2.4968, 0]}
    - {from: room_23, point: [41.8889, -1.4324, 0]}
- name: d27
  door_corner_pt_1: [43.5499, 0.0000]
  door_corner_pt_2: [44.4717, 0.0000]
  approach:
    - {from: corridor, point: [43.5499, 0.0000, 0]}
    - {from: room_23, point: [44.4717, 0.0000, 0]}
- name: d28
  door_corner_pt_1: [45.6694, 0.0000]
  door_corner_pt_2: [46.4823, 0.0000]
  approach:
    - {from: corridor, point: [45.6694, 0.0000, 0]}
    - {from: room_24, point: [46.4823, 0.0000, 0]}
- name: d29
  door_corner_pt_1: [48.2244, -2.2132]
  door_corner_pt_2: [48.2244, -1.2082]
  approach:
    - {from: room_24, point: [48.2244, -2.2132, 0]}
    - {from: room_25, point: [48.2244, -1.2082, 0]}
