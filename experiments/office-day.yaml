# A working week in the office's day (worlds/office-day.yaml; docs/deployment.md): each run is
# one robot that, from 08:00 to 18:00 on 5 days, carries out task after task into the target
# room, 15 minutes apart, while class breaks fill the north corridor, door_top's helpers go to
# lunch and nobody answers door_bottom after 17:30. The oracle measures the three competitive
# plans in every window of the day's schedule.
world: office-day
agents: [tmp, tp-rl, tmp-rl, tmp-rl-t4]
runs: 10
seed: 7
deployment:
  days: 5
  day: {from: "08:00", to: "18:00"}
  gap: 900                  # s from a task's end to the next one's start
  oracle_executions: 10
  tasks:
    - name: into_target
      from: start_area
      to: target
      weight: 1
      plans: [[door_top], [door_1, door_2, door_3], [door_bottom]]
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres
  door_timeout: 120
  failure_reward: -300
