# The smoke experiment: all three agents x 2 runs x 5 episodes on the slow-door test world.
# Finishes in seconds; the tests and `tools/quickstart.sh` use it.
world: slow_door
agents: [tmp, tp-rl, tmp-rl]
runs: 2
episodes: 5
seed: 7
tasks:
  - {name: into_room_b, from: west_end, to: room_b}
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres    # the paper's one scale for metres and seconds; or: seconds
  door_timeout: 120
  failure_reward: -300
