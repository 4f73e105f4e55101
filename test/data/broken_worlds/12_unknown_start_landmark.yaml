# expect: 21:19: error: start names an unknown landmark 'office' (known: home) (start.landmark)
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
    open_time: {mean: 20, stddev: 10}
landmarks:
  - {name: home, pose: [1, 1, 0]}
start: {landmark: office}
