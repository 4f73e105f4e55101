# expect: 19:7: error: no open time from 00:00 to 08:00; add {mean: seconds, stddev: seconds} without from/to for the rest of the day (doors[0].open_time)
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
    width: 1.0
    open_time: 
      - {from: "08:00", to: "12:00", mean: 20, stddev: 10}
      - {from: "12:00", to: "17:30", mean: 90, stddev: 30}
landmarks:
  - {name: home, pose: [1, 1, 0]}
start: {landmark: home}
