# expect: 18:22: error: approach pose of door 'door' for 'east' stands in the leaf's swing (hinged at its start and swinging into 'east'): it is inside the quarter disc of radius 1 m about the hinge; move the pose out of it, or set hinge: or swings_into: (doors[0].approach.east)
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
    swings_into: east
    approach: {east: [5.6, 3, 180]}
    open_time: {mean: 20, stddev: 10}
landmarks:
  - {name: home, pose: [1, 1, 0]}
start: {landmark: home}
