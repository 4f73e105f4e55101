# expect: 14:47: error: crowd 'break' names an unknown region 'attic' (known: hall_w, hall_e) (crowds[0].regions[1])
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
crowds:
  - {name: break, count: 3, regions: [hall_w, attic]}
