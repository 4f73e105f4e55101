world: slow_door
agents: [tmp, dqn]
tasks:
  - {from: west_end, to: room_b}
