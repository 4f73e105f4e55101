# The paper's main experiment on its real floor (BWI 3NE, worlds/bwi-3ne.yaml): TMP, TP-RL and
# TMP-RL from the open area on the west side into l3_414b, whose three doors give the three
# competitive plans (its top door d3_414b2; d3_414a1, d3_414a3 and d3_414b3 through l3_414a and
# l3_414; its bottom door d3_414b1). `tmprl reproduce --world bwi-3ne` runs it.
world: bwi-3ne
agents: [tmp, tp-rl, tmp-rl]
runs: 50
episodes: 40
seed: 2019
tasks:
  - {name: to_414b, from: open_area, to: l3_414b}
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres
