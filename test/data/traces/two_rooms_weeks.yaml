# Two weeks on the two traced rooms (their door answered on weekdays 09:00-17:00), every day from
# 08:30 to 09:30: the deployment's calendar, ground truth, dated oracle and the periodic learner's
# claims end to end, in seconds (test/CMakeLists.txt: cli.deploy_traced_weeks).
world: two_rooms_traced.yaml
agents: [tmp, tp-rl, tmp-rl, tmp-rl-t4, tmp-rl-fremen]
runs: 1
seed: 2
record: none
deployment:
  start_date: "2026-01-05"
  days: 14
  quick_days: 14
  day: {from: "08:30", to: "09:30"}
  gap: 120
  oracle_executions: 2
  oracle_window: 1800
  tasks:
    - {name: across, from: home, to: east, plans: [[door]]}
learning:
  door_timeout: 30
  failure_reward: -100
