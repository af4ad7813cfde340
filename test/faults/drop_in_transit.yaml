# 5 s after sim step 1500, once the robot carries, the component falls (DROPPED: grasped again where it fell, level 1; a repair fetches it anew when that fails).
faults:
  - {type: DROP_IN_TRANSIT, step: 1500, params: {delay: 5.0}}
