# The two rooms, their door answered on weekdays from 09:00 to 17:00 (weekday_hours.txt).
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
    open_time: {trace: weekday_hours.txt, mean: 5, stddev: 1}
landmarks:
  - {name: home, pose: [2, 3, 0]}
  - {name: away, pose: [8, 3, 180]}
start: {landmark: home}
