- name: d0
  door_corner_pt_1: [2.8849, 0.9481]
  door_corner_pt_2: [3.8711, 0.5295]
  approach:
    - {from: corridor, point: [2.8849, 0.9481, 0]}
    - {from: room_1, point: [3.8711, 0.5295, 0]}
- name: d1
  door_corner_pt_1: [5.3300, -0.0897]
  door_corner_pt_2: [6.0667, -0.4024]
  approach:
    - {from: corridor, point: [5.3300, -0.0897, 0]}
    - {from: room_2, point: [6.0667, -0.4024, 0]}
- name: d2
  door_corner_pt_1: [12.9993, -3.3451]
  door_corner_pt_2: [13.7638, -3.6697]
  approach:
    - {from: corridor, point: [12.9993, -3.3451, 0]}
    - {from: room_3, point: [13.7638, -3.6697, 0]}
- name: d3
  door_corner_pt_1: [16.1199, -4.6698]
  door_corner_pt_2: [17.0923, -5.0825]
  approach:
    - {from: corridor, point: [16.1199, -4.6698, 0]}
    - {from: room_4, point: [17.0923, -5.0825, 0]}
- name: d4
  door_corner_pt_1: [19.3611, -6.0456]
  door_corner_pt_2: [20.1190, -6.3673]
  approach:
    - {from: corridor, point: [19.3611, -6.0456, 0]}
    - {from: room_5, point: [20.1190, -6.3673, 0]}
- name: d5
  door_corner_pt_1: [22.7809, -7.4972]
  door_corner_pt_2: [23.5482, -7.8229]
  approach:
    - {from: corridor, point: [22.7809, -7.4972, 0]}
    - {from: room_6, point: [23.5482, -7.8229, 0]}
- name: d6
  door_corner_pt_1: [1.0387, -0.4409]
  door_corner_pt_2: [1.9501, -0.8278]
  approach:
    - {from: corridor, point: [1.0387, -0.4409, 0]}
    - {from: room_7, point: [1.9501, -0.8278, 0]}
- name: d7
  door_corner_pt_1: [1.4473, -4.6887]
  door_corner_pt_2: [1.8005, -3.8566]
  approach:
    - {from: room_7, point: [1.4473, -4.6887, 0]}
    - {from: room_8, point: [1.8005, -3.8566, 0]}
- name: d8
  door_corner_pt_1: [3.7201, -1.5791]
  door_corner_pt_2: [4.6799, -1.9865]
  approach:
    - {from: corridor, point: [3.7201, -1.5791, 0]}
    - {from: room_8, point: [4.6799, -1.9865, 0]}
- name: d9
  door_corner_pt_1: [6.8893, -2.9243]
  door_corner_pt_2: [7.8521, -3.3330]
  approach:
    - {from: corridor, point: [6.8893, -2.9243, 0]}
    - {from: room_9, point: [7.8521, -3.3330, 0]}
- name: d10
  door_corner_pt_1: [11.8618, -5.0350]
  door_corner_pt_2: [13.1161, -5.5675]
  approach:
    - {from: corridor, point: [11.8618, -5.0350, 0]}
    - {from: room_10, point: [13.1161, -5.5675, 0]}
- name: d11
  door_corner_pt_1: [13.0430, -8.6023]
  door_corner_pt_2: [13.3887, -7.7880]
  approach:
    - {from: room_10, point: [13.0430, -8.6023, 0]}
    - {from: room_11, point: [13.3887, -7.7880, 0]}
- name: d12
  door_corner_pt_1: [14.8021, -6.2831]
  door_corner_pt_2: [15.7663, -6.6924]
  approach:
    - {from: corridor, point: [14.8021, -6.2831, 0]}
    - {from: room_11, point: [15.7663, -6.6924, 0]}
- name: d13
  door_corner_pt_1: [16.1127, -10.1903]
  door_corner_pt_2: [16.4589, -9.3747]
  approach:
    - {from: room_11, point: [16.1127, -10.1903, 0]}
    - {from: room_12, point: [16.4589, -9.3747, 0]}
