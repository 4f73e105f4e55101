# expect: 14:5: error: crowd 'break' of 40 people does not fit its regions: 16 m^2 of free space hold at most 15 (1 m^2 each) (crowds[0])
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
  - {name: break, count: 40, regions: [hall_w]}
