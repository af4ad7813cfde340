# Level 1: a box appears 1 m ahead at the start of the 2nd Goto and goes after 3 s (BLOCKED; the retry succeeds).
faults:
  - {type: TRANSIENT_OBSTACLE, step: 200, duration: 3.0, params: {distance: 1.0}}
