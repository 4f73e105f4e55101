# The paper's floor (worlds/bwi-3ne.yaml, the third floor of the Gates Dell Complex) with a
# working day (docs/people.md): the same map, doors and regions, with people, class breaks in
# the main corridor and doors whose answers depend on the time of day.
#
#   all day        someone walks the main corridor l3_400 from end to end and back;
#                  every door opens in N(20 s, 10 s) unless said below
#   10:50-11:10    class break: 15 people fill the main corridor l3_400 and wander
#   12:00-13:00    lunch: nobody in l3_414b's north door d3_414b2 answers fast, N(90 s, 30 s)
#   12:50-13:10    class break
#   14:50-15:10    class break
#   17:30-24:00    nobody answers l3_414b's bottom door d3_414b1 (else N(60 s, 10 s))
#
# The target room l3_414b has three doors, as in the paper's public code: from the open area
# the open area the robot goes along the main corridor l3_400 to d3_414b2, or through l3_414a
# and l3_414 to d3_414b3, or round by the south corridor l3_500 to d3_414b1. Class breaks slow
# or jam the main corridor; lunch and the evening change which door is worth waiting at.
# Units are metres; angles are degrees; times of day are HH:MM.
name: bwi-3ne-day
robot: ../models/segbot.yaml
map:
  file: maps/bwi-3ne/3ne.yaml
  doors: maps/bwi-3ne/doors.yaml
  locations: maps/bwi-3ne/locations.yaml
  objects: maps/bwi-3ne/objects.yaml
  connectivity: maps/bwi-3ne/connectivity.yaml   # compared with the geometry, not trusted
  corridors: [l3_400, l3_500]
  open_time: {mean: 20, stddev: 10}
  open_times:
    d3_414b1:                 # nobody answers after 17:30
      - {from: "17:30", to: "24:00", never: true}
      - {mean: 60, stddev: 10}
    d3_414b2:                 # lunch: the helpers are away
      - {from: "12:00", to: "13:00", mean: 90, stddev: 30}
      - {mean: 20, stddev: 10}
landmarks:
  - {name: open_area, pose: [-5.5, 11.5, 0]}
  - {name: desk_414b, pose: [23.5, 11.7, 0]}
people:
  # someone who walks the main corridor and back all day
  - {name: walker, route: [[-1.5, 12.4], [27, 12.4]], speed: 1.0, loop: false}
crowds:
  # class breaks: the main corridor fills from its ends, then empties the same way
  - name: class_break
    count: 15
    regions: [l3_400]
    speed: [0.8, 1.3]
    active:
      - {from: "10:50", to: "11:10"}
      - {from: "12:50", to: "13:10"}
      - {from: "14:50", to: "15:10"}
start: {landmark: open_area}
