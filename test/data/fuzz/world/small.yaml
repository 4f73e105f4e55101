# A small test world: a corridor along the south with two rooms above it, joined to the
# corridor and to each other by doors. Units are metres; angles are degrees.
name: small
robot: ../models/segbot.yaml
wall_thickness: 0.1
walls:
  # outer walls
  - [0, 0, 12, 0]
  - [12, 0, 12, 7]
  - [12, 7, 0, 7]
  - [0, 7, 0, 0]
  # the corridor's north wall, with gaps for door_a and door_b
  - [0, 2, 2.5, 2]
  - [3.5, 2, 8.5, 2]
  - [9.5, 2, 12, 2]
  # between the rooms, with a gap for door_ab
  - [6, 2, 6, 4]
  - [6, 5, 6, 7]
regions:
  - {name: corridor, kind: corridor, rect: [0, 0, 12, 2]}
  - {name: room_a, rect: [0, 2, 6, 7]}
  - {name: room_b, rect: [6, 2, 12, 7]}
doors:
  - name: door_a
    between: [corridor, room_a]
    center: [3, 2]
    yaw: 0
    width: 1.0
    open_time: {mean: 20, stddev: 10}
  - name: door_b
    between: [corridor, room_b]
    center: [9, 2]
    yaw: 0
    width: 1.0
    open_time: {mean: 60, stddev: 10}
  - name: door_ab
    between: [room_a, room_b]
    center: [6, 4.5]
    yaw: 90
    width: 1.0
    approach:
      room_a: [5.2, 4.5, 0]
      room_b: [6.8, 4.5, 180]
    open_time: {mean: 5, stddev: 1}
landmarks:
  - {name: west_end, pose: [1, 1, 0]}
  - {name: east_end, pose: [11, 1, 180]}
  - {name: desk_a, pose: [1.5, 5.5]}
  - {name: desk_b, pose: [10.5, 5.5]}
start: {landmark: west_end}
