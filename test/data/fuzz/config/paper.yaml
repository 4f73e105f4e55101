# The paper's main experiment (section 5.3.1): TMP, TP-RL and TMP-RL, 50 runs x 40 episodes,
# from the open space into the target room of the office. `tmprl reproduce` runs it.
world: office
agents: [tmp, tp-rl, tmp-rl]
runs: 50
episodes: 40
seed: 2019
tasks:
  - {name: to_target, from: start_area, to: target}
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres
