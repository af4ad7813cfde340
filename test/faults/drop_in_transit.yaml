# 5 s after sim step 1500, once the robot carries, the component falls (DROPPED: repair or re-plan retrieves it again).
faults:
  - {type: DROP_IN_TRANSIT, step: 1500, params: {delay: 5.0}}
