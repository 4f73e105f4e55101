# A corridor 24 m long and 3 m wide with ten people walking it both ways, end to end and back:
# the robot crosses it among them (the safety test of docs/people.md).
name: busy_corridor
robot: ../../../models/segbot.yaml
walls:
  - [0, 0, 24, 0]
  - [24, 0, 24, 3]
  - [24, 3, 0, 3]
  - [0, 3, 0, 0]
regions:
  - {name: corridor, kind: corridor, rect: [0, 0, 24, 3]}
people:
  - {name: e1, route: [[1.0, 0.6], [23.0, 0.6]], speed: 1.3, loop: false}
  - {name: e2, route: [[1.0, 1.2], [23.0, 1.2]], speed: 1.0, loop: false}
  - {name: e3, route: [[1.0, 1.8], [23.0, 1.8]], speed: 1.2, loop: false}
  - {name: e4, route: [[1.0, 2.4], [23.0, 2.4]], speed: 0.9, loop: false}
  - {name: e5, route: [[1.0, 1.5], [23.0, 1.5]], speed: 1.4, loop: false}
  - {name: w1, route: [[23.0, 2.4], [1.0, 2.4]], speed: 1.1, loop: false}
  - {name: w2, route: [[23.0, 1.8], [1.0, 1.8]], speed: 1.3, loop: false}
  - {name: w3, route: [[23.0, 1.2], [1.0, 1.2]], speed: 0.8, loop: false}
  - {name: w4, route: [[23.0, 0.6], [1.0, 0.6]], speed: 1.2, loop: false}
  - {name: w5, route: [[23.0, 1.5], [1.0, 1.5]], speed: 1.0, loop: false}
landmarks:
  - {name: west, pose: [0.6, 1.5, 0]}
  - {name: east, pose: [23.4, 1.5, 180]}
start: {landmark: west}
