# expect: 2:1: error: expected a mapping of keys to values
- just
- a list
