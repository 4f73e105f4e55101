# The learning test world: from the west end of the corridor into room_b there are four ways.
#   door_b            the shortest drive (7.5 m), but slow to open (mean 60 s)
#   door_c, door_d    long drives east (39 m, 45 m), and slow (means 40 s, 45 s)
#   door_a + door_ab  through room_a: the most actions (6), 8.6 m, both doors quick (2 s)
# Counting metres (TMP) picks door_b and keeps it; counting actions (TP-RL) tries the three
# 3-action plans before the 6-action one; TMP-RL learns door_b is slow and moves to room_a's
# way, whose motion cost already beats the long drives.
name: slow_door
robot: ../models/segbot.yaml
wall_thickness: 0.1
walls:
  - [0, 0, 48, 0]
  - [48, 0, 48, 8]
  - [48, 8, 0, 8]
  - [0, 8, 0, 0]
  # the corridor's north wall, with gaps for door_a (x = 4), door_b (7), door_c (40), door_d (46)
  - [0, 2, 3.5, 2]
  - [4.5, 2, 6.5, 2]
  - [7.5, 2, 39.5, 2]
  - [40.5, 2, 45.5, 2]
  - [46.5, 2, 48, 2]
  # between the rooms, with a gap for door_ab (y = 5)
  - [6, 2, 6, 4.5]
  - [6, 5.5, 6, 8]
regions:
  - {name: corridor, kind: corridor, rect: [0, 0, 48, 2]}
  - {name: room_a, rect: [0, 2, 6, 8]}
  - {name: room_b, rect: [6, 2, 48, 8]}
doors:
  - {name: door_a, between: [corridor, room_a], center: [4, 2], yaw: 0, width: 1.0, open_time: {mean: 2, stddev: 0.5}}
  - {name: door_b, between: [corridor, room_b], center: [7, 2], yaw: 0, width: 1.0, open_time: {mean: 60, stddev: 5}}
  - {name: door_c, between: [corridor, room_b], center: [40, 2], yaw: 0, width: 1.0, open_time: {mean: 40, stddev: 5}}
  - {name: door_d, between: [corridor, room_b], center: [46, 2], yaw: 0, width: 1.0, open_time: {mean: 45, stddev: 5}}
  - {name: door_ab, between: [room_a, room_b], center: [6, 5], yaw: 90, width: 1.0, open_time: {mean: 2, stddev: 0.5}}
landmarks:
  - {name: west_end, pose: [1, 1, 0]}
  - {name: east_end, pose: [44, 1, 180]}
  - {name: desk_a, pose: [3, 6]}
  - {name: desk_b, pose: [30, 6]}
start: {landmark: west_end}
