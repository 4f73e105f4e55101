# expect: 14:33: error: waypoint 1 of person 'ann' at (12, 1) is outside every region (people[0].route[1])
walls:
  - [0, 0, 10, 0]
  - [10, 0, 10, 4]
  - [10, 4, 0, 4]
  - [0, 4, 0, 0]
regions:
  - {name: hall_w, kind: corridor, rect: [0, 0, 5, 4]}
  - {name: hall_e, kind: corridor, rect: [5, 0, 10, 4]}
landmarks:
  - {name: home, pose: [1, 1, 0]}
start: {landmark: home}
people:
  - {name: ann, route: [[2, 2], [12, 1]]}
