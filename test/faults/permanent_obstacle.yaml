# Level 2: a box appears 1.2 m ahead of the robot at the start of its first Goto (the first retrieve drive) and stays: the retries are BLOCKED, the repair drives round the reported obstacle.
faults:
  - {type: PERMANENT_OBSTACLE, next: goto, params: {distance: 1.2, size: 0.3}}
