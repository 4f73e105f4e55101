# expect: 17:18: error: door 'door' swings into 'north', which it does not join (doors[0].swings_into)
walls:
  - [0, 0, 10, 0]
  - [10, 0, 10, 6]
  - [10, 6, 0, 6]
  - [0, 6, 0, 0]
  - [5, 0, 5, 2.5]
  - [5, 3.5, 5, 6]
regions:
  - {name: west, rect: [0, 0, 5, 6]}
  - {name: east, rect: [5, 0, 10, 6]}
doors:
  - name: door
    between: [west, east]
    center: [5, 3]
    yaw: 90
    swings_into: north
    open_time: {mean: 20, stddev: 10}
landmarks:
  - {name: home, pose: [1, 1, 0]}
start: {landmark: home}
