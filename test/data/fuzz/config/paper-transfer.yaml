# The paper's transfer experiment (section 5.3.2): three start positions in turn, 15 episodes
# each, with learned values kept across the switches. `tmprl reproduce` also runs it with
# keep_values: false (each later task learned from scratch) to compare.
world: office
agents: [tp-rl, tmp-rl]
runs: 40
seed: 2020
tasks:
  - {name: from_start_area, from: start_area, to: target}
  - {name: from_printer, from: printer, to: target}
  - {name: from_mail_room, from: mail_room, to: target}
schedule:
  - {task: from_start_area, episodes: 15}
  - {task: from_printer, episodes: 15, keep_values: true}
  - {task: from_mail_room, episodes: 15, keep_values: true}
learning:
  alpha: 0.1
  beta: 0.5
  epsilon: 0.1
  motion_units: metres
