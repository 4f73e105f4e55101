# The office's working day (worlds/office-day.yaml: its people, class breaks and doors) with a
# fleet of three robots, each starting at a landmark of its own (docs/fleet.md).
extends: office-day.yaml
name: office-fleet
robots:
  - {name: alpha, start: {landmark: start_area}}
  - {name: beta, start: {landmark: printer}}
  - {name: gamma, start: {landmark: mail_room}}
