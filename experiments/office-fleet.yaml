# A fleet's working days in the office (worlds/office-fleet.yaml; docs/fleet.md, "Fleet
# deployments"): three robots carry out one stream of tasks into the target room from 11:00 to
# 14:00, each task going to the robot free first. The north corridor fills at the 12:50 class
# break and door_top's helpers are at lunch from 12:00 to 13:00. Each agent learns once with a
# learner per robot (independent) and once with one learner for the fleet (tmp-rl-shared).
# Every door has a closer: the world is not reset between tasks, and a door shuts 20 s after the
# last robot has gone through it, unless another follows close behind.
world: office-fleet
agents: [tmp-rl]
runs: 6
seed: 7
deployment:
  robots: 3
  fleet_learning: [independent, shared]
  closes_after: 20
  days: 2
  day: {from: "11:00", to: "14:00"}
  gap: [120, 480]           # s from a robot's task's end to its next one
  oracle_executions: 10
  quick_days: 1
  quick_runs: 2
  tasks:
    - name: into_target
      from: start_area
      to: target
      weight: 1
      plans: [[door_top], [door_1, door_2, door_3], [door_bottom]]
