- name: start
  point: [0.8, 0.85, 0.0]
- name: desk_b
  point: [6.9, 4.1, 0.0]
