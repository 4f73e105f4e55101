# A corridor 2 m wide whose middle 4 m are thronged all day by a crowd that wanders there and
# never leaves a way through for long: the robot waits, then gives up (Blocked after
# jam_timeout, docs/people.md).
name: pacing
robot: ../../../models/segbot.yaml
walls:
  - [0, 0, 14, 0]
  - [14, 0, 14, 2]
  - [14, 2, 0, 2]
  - [0, 2, 0, 0]
regions:
  - {name: west, kind: corridor, rect: [0, 0, 5, 2]}
  - {name: middle, kind: corridor, rect: [5, 0, 9, 2]}
  - {name: east, kind: corridor, rect: [9, 0, 14, 2]}
crowds:
  - {name: throng, count: 5, regions: [middle], speed: [0.4, 0.8]}
landmarks:
  - {name: home, pose: [1, 1, 0]}
  - {name: away, pose: [13, 1, 180]}
start: {landmark: home}
