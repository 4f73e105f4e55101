# expect: 20:9: error: open-time window 12:00-13:00 overlaps 08:00-12:30 (doors[0].open_time[1])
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
      - {from: "08:00", to: "12:30", mean: 20, stddev: 10}
      - {from: "12:00", to: "13:00", mean: 90, stddev: 30}
      - {mean: 20, stddev: 10}
landmarks:
  - {name: home, pose: [1, 1, 0]}
start: {landmark: home}
