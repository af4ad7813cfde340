# Level 1: a box appears on the first Goto's path 1 m ahead of the robot and goes after 5 s (BLOCKED; a retry succeeds).
faults:
  - {type: TRANSIENT_OBSTACLE, next: goto, duration: 5.0, params: {distance: 1.0}}
