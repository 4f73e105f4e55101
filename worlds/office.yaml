# The office: a ring of corridors (south, north, west, east) around a 4 x 3 block of
# offices, each office with one door onto a corridor. 30 regions, 12 doors. Units are
# metres; angles are degrees.
name: office
robot: ../models/segbot.yaml
wall_thickness: 0.1
walls:
  - [0, 0, 50, 0]
  - [50, 0, 50, 30]
  - [50, 30, 0, 30]
  - [0, 30, 0, 0]
  - [3, 3, 8, 3]
  - [9, 3, 19, 3]
  - [20, 3, 30, 3]
  - [31, 3, 41, 3]
  - [42, 3, 47, 3]
  - [3, 11, 19, 11]
  - [20, 11, 47, 11]
  - [3, 19, 30, 19]
  - [31, 19, 47, 19]
  - [3, 27, 8, 27]
  - [9, 27, 19, 27]
  - [20, 27, 30, 27]
  - [31, 27, 41, 27]
  - [42, 27, 47, 27]
  - [3, 3, 3, 13.5]
  - [3, 14.5, 3, 27]
  - [14, 3, 14, 27]
  - [25, 3, 25, 27]
  - [36, 3, 36, 27]
  - [47, 3, 47, 13.5]
  - [47, 14.5, 47, 27]
regions:
  - {name: corridor_s1, kind: corridor, rect: [0, 0, 10, 3]}
  - {name: corridor_s2, kind: corridor, rect: [10, 0, 20, 3]}
  - {name: corridor_s3, kind: corridor, rect: [20, 0, 30, 3]}
  - {name: corridor_s4, kind: corridor, rect: [30, 0, 40, 3]}
  - {name: corridor_s5, kind: corridor, rect: [40, 0, 50, 3]}
  - {name: corridor_n1, kind: corridor, rect: [0, 27, 10, 30]}
  - {name: corridor_n2, kind: corridor, rect: [10, 27, 20, 30]}
  - {name: corridor_n3, kind: corridor, rect: [20, 27, 30, 30]}
  - {name: corridor_n4, kind: corridor, rect: [30, 27, 40, 30]}
  - {name: corridor_n5, kind: corridor, rect: [40, 27, 50, 30]}
  - {name: corridor_w1, kind: corridor, rect: [0, 3, 3, 9]}
  - {name: corridor_w2, kind: corridor, rect: [0, 9, 3, 15]}
  - {name: corridor_w3, kind: corridor, rect: [0, 15, 3, 21]}
  - {name: corridor_w4, kind: corridor, rect: [0, 21, 3, 27]}
  - {name: corridor_e1, kind: corridor, rect: [47, 3, 50, 9]}
  - {name: corridor_e2, kind: corridor, rect: [47, 9, 50, 15]}
  - {name: corridor_e3, kind: corridor, rect: [47, 15, 50, 21]}
  - {name: corridor_e4, kind: corridor, rect: [47, 21, 50, 27]}
  - {name: office_00, rect: [3, 3, 14, 11]}
  - {name: office_01, rect: [14, 3, 25, 11]}
  - {name: office_02, rect: [25, 3, 36, 11]}
  - {name: office_03, rect: [36, 3, 47, 11]}
  - {name: office_10, rect: [3, 11, 14, 19]}
  - {name: office_11, rect: [14, 11, 25, 19]}
  - {name: office_12, rect: [25, 11, 36, 19]}
  - {name: office_13, rect: [36, 11, 47, 19]}
  - {name: office_20, rect: [3, 19, 14, 27]}
  - {name: office_21, rect: [14, 19, 25, 27]}
  - {name: office_22, rect: [25, 19, 36, 27]}
  - {name: office_23, rect: [36, 19, 47, 27]}
doors:
  - {name: door_00, between: [corridor_s1, office_00], center: [8.5, 3], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_01, between: [corridor_s2, office_01], center: [19.5, 3], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_02, between: [corridor_s4, office_02], center: [30.5, 3], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_03, between: [corridor_s5, office_03], center: [41.5, 3], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_10, between: [corridor_w2, office_10], center: [3, 14], yaw: 90, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_11, between: [office_01, office_11], center: [19.5, 11], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_12, between: [office_22, office_12], center: [30.5, 19], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_13, between: [corridor_e2, office_13], center: [47, 14], yaw: 90, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_20, between: [corridor_n1, office_20], center: [8.5, 27], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_21, between: [corridor_n2, office_21], center: [19.5, 27], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_22, between: [corridor_n4, office_22], center: [30.5, 27], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_23, between: [corridor_n5, office_23], center: [41.5, 27], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
landmarks:
  - {name: lobby, pose: [1.5, 1.5, 0]}
  - {name: mail_room, pose: [48.5, 1.5, 180]}
  - {name: kitchen, pose: [1.5, 28.5, 0]}
  - {name: printer, pose: [25, 28.5, 0]}
start: {landmark: lobby}
