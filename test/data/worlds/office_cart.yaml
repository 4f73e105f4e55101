# The office (worlds/office.yaml) with a cart in its lobby: a cylinder obstacle, for the replay
# viewer's browser test (it must draw every obstacle kind).
#           about 45.5 m
#   plan 3  the bottom door (door_bottom): 3 actions, about 53.1 m
# door_bottom opens in N(60 s, 10 s), every other door in N(20 s, 10 s).
# Units are metres; angles are degrees.
name: office
robot: ../../../models/segbot.yaml
wall_thickness: 0.1
walls:
  # the outer walls
  - [0, 0, 56, 0]
  - [56, 0, 56, 34]
  - [56, 34, 0, 34]
  - [0, 34, 0, 0]
  # the middle band's south side (a gap for door_bottom) and north side (a gap for door_top)
  - [14, 4, 51.5, 4]
  - [52.5, 4, 56, 4]
  - [14, 24, 54.3, 24]
  - [55.3, 24, 56, 24]
  # the west side of room_a onto the lobby (door_1), and the walls between the rooms (door_2, door_3)
  - [14, 4, 14, 13.5]
  - [14, 14.5, 14, 24]
  - [30, 4, 30, 13.5]
  - [30, 14.5, 30, 24]
  - [46, 4, 46, 13.5]
  - [46, 14.5, 46, 24]
  # the north corridor's north side, with a gap for each office door, and the offices' walls
  - [14, 28, 16.5, 28]
  - [17.5, 28, 22.5, 28]
  - [23.5, 28, 28.5, 28]
  - [29.5, 28, 34.5, 28]
  - [35.5, 28, 40.5, 28]
  - [41.5, 28, 46.5, 28]
  - [47.5, 28, 52.5, 28]
  - [53.5, 28, 56, 28]
  - [14, 28, 14, 34]
  - [20, 28, 20, 34]
  - [26, 28, 26, 34]
  - [32, 28, 32, 34]
  - [38, 28, 38, 34]
  - [44, 28, 44, 34]
  - [50, 28, 50, 34]
  # the lobby's east side beside the corridors is open; beside the offices it is walled (above)
obstacles:
  - {name: cart, cylinder: {center: [10, 3], radius: 0.45}}
regions:
  - {name: lobby_1, kind: corridor, rect: [0, 0, 14, 8.5]}
  - {name: lobby_2, kind: corridor, rect: [0, 8.5, 14, 17]}
  - {name: lobby_3, kind: corridor, rect: [0, 17, 14, 25.5]}
  - {name: lobby_4, kind: corridor, rect: [0, 25.5, 14, 34]}
  - {name: corridor_s1, kind: corridor, rect: [14.0, 0, 19.25, 4]}
  - {name: corridor_s2, kind: corridor, rect: [19.25, 0, 24.5, 4]}
  - {name: corridor_s3, kind: corridor, rect: [24.5, 0, 29.75, 4]}
  - {name: corridor_s4, kind: corridor, rect: [29.75, 0, 35.0, 4]}
  - {name: corridor_s5, kind: corridor, rect: [35.0, 0, 40.25, 4]}
  - {name: corridor_s6, kind: corridor, rect: [40.25, 0, 45.5, 4]}
  - {name: corridor_s7, kind: corridor, rect: [45.5, 0, 50.75, 4]}
  - {name: corridor_s8, kind: corridor, rect: [50.75, 0, 56.0, 4]}
  - {name: corridor_n1, kind: corridor, rect: [14.0, 24, 19.25, 28]}
  - {name: corridor_n2, kind: corridor, rect: [19.25, 24, 24.5, 28]}
  - {name: corridor_n3, kind: corridor, rect: [24.5, 24, 29.75, 28]}
  - {name: corridor_n4, kind: corridor, rect: [29.75, 24, 35.0, 28]}
  - {name: corridor_n5, kind: corridor, rect: [35.0, 24, 40.25, 28]}
  - {name: corridor_n6, kind: corridor, rect: [40.25, 24, 45.5, 28]}
  - {name: corridor_n7, kind: corridor, rect: [45.5, 24, 50.75, 28]}
  - {name: corridor_n8, kind: corridor, rect: [50.75, 24, 56.0, 28]}
  - {name: room_a, rect: [14, 4, 30, 24]}
  - {name: room_b, rect: [30, 4, 46, 24]}
  - {name: target, rect: [46, 4, 56, 24]}
  - {name: office_n1, rect: [14, 28, 20, 34]}
  - {name: office_n2, rect: [20, 28, 26, 34]}
  - {name: office_n3, rect: [26, 28, 32, 34]}
  - {name: office_n4, rect: [32, 28, 38, 34]}
  - {name: office_n5, rect: [38, 28, 44, 34]}
  - {name: office_n6, rect: [44, 28, 50, 34]}
  - {name: office_n7, rect: [50, 28, 56, 34]}
doors:
  - {name: door_1, between: [lobby_2, room_a], center: [14, 14.0], yaw: 90, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_2, between: [room_a, room_b], center: [30, 14.0], yaw: 90, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_3, between: [room_b, target], center: [46, 14.0], yaw: 90, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_top, between: [corridor_n8, target], center: [54.8, 24], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_bottom, between: [corridor_s8, target], center: [52.0, 4], yaw: 0, width: 1.0, open_time: {mean: 60, stddev: 10}}
  - {name: door_n1, between: [corridor_n1, office_n1], center: [17, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_n2, between: [corridor_n2, office_n2], center: [23, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_n3, between: [corridor_n3, office_n3], center: [29, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_n4, between: [corridor_n5, office_n4], center: [35, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_n5, between: [corridor_n6, office_n5], center: [41, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_n6, between: [corridor_n7, office_n6], center: [47, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
  - {name: door_n7, between: [corridor_n8, office_n7], center: [53, 28], yaw: 0, width: 1.0, open_time: {mean: 20, stddev: 10}}
landmarks:
  - {name: start_area, pose: [2, 10.1, 0]}       # the paper's start, in the open space
  - {name: printer, pose: [3, 31, 0]}            # a second start, for the transfer experiment
  - {name: mail_room, pose: [23, 31.5, 270]}     # a third, in office_n2
  - {name: kitchen, pose: [7, 2, 0]}
start: {landmark: start_area}
