# Level 2: a box appears on the path of the Goto running at sim step 3000 and stays: the retries are BLOCKED, the repair drives round the reported obstacle.
faults:
  - {type: PERMANENT_OBSTACLE, step: 3000, params: {distance: 1.2, size: 0.3}}
