# expect: 17:14: error: the window ends (10:50) before it starts (11:10) (crowds[0].active[0])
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
  - name: break
    count: 3
    regions: [hall_w]
    active: [{from: "11:10", to: "10:50"}]
