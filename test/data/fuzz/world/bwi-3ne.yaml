# The paper's floor: the third floor (north-east) of the Gates Dell Complex, UT Austin, where
# the BWI segbots and the paper's TMP-RL robot ran. The geometry, doors, regions and the two
# objects come from BWI's real map files in maps/bwi-3ne/ (see its README); this file adds
# what they lack: the robot, the doors' open-time distributions and the start pose.
#
# The scenario of the paper's public code: the target room l3_414b has three doors. Its
# bottom door d3_414b1 opens in N(60 s, 10 s); every other door opens in N(20 s, 10 s).
# The robot starts in the open area on the west side (l3_410), between the two corridors.
# Units are metres; angles are degrees.
name: bwi-3ne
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
    d3_414b1: {mean: 60, stddev: 10}
landmarks:
  - {name: open_area, pose: [-5.5, 11.5, 0]}
  - {name: desk_414b, pose: [23.5, 11.7, 0]}
start: {landmark: open_area}
