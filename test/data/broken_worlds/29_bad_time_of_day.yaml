# expect: 14:64: error: expected a time of day HH:MM or HH:MM:SS (00:00 to 24:00), not '25:00' (crowds[0].active[0].from)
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
  - {name: break, count: 3, regions: [hall_w], active: [{from: "25:00", to: "26:00"}]}
