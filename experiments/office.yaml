# The main job of `tools/quickstart.sh run`: the three agents on the built-in office world.
# (The provisional office gives each office one door, so the task has one way through two
# doors; the paper's office, with competing routes, is issue 7's.)
world: office
agents: [tmp, tp-rl, tmp-rl]
runs: 3
episodes: 10
seed: 1
tasks:
  - {name: lobby_to_office_12, from: lobby, to: office_12}
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres
