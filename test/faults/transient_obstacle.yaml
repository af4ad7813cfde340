# Level 1: a box appears on the first Goto's path 1 m ahead of the robot and goes after 12 s
# (BLOCKED; the retry, 8 s later with test/config/executive_retry_delay.yaml, succeeds).
faults:
  - {type: TRANSIENT_OBSTACLE, next: goto, duration: 12.0, params: {distance: 1.0}}
