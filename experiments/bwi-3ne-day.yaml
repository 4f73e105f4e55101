# A working week on the paper's real floor with a day (worlds/bwi-3ne-day.yaml;
# docs/deployment.md): from the open area into l3_414b, 08:00 to 18:00 on 5 days, 15 minutes
# apart, while class breaks fill the main corridor l3_400, d3_414b2's helpers go to lunch and
# nobody answers d3_414b1 after 17:30. The oracle measures l3_414b's three ways in.
world: bwi-3ne-day
agents: [tmp, tp-rl, tmp-rl, tmp-rl-t4]
runs: 10
seed: 7
deployment:
  days: 5
  day: {from: "08:00", to: "18:00"}
  gap: 900
  oracle_executions: 10
  tasks:
    - name: into_414b
      from: open_area
      to: l3_414b
      weight: 1
      plans: [[d3_414b2], [d3_414a1, d3_414a3, d3_414b3], [d3_414b1]]
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres
  door_timeout: 120
  failure_reward: -300
