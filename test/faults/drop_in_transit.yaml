# 5 s after behaviour step 1500 (30 simulated s of behaviours), once the robot carries, the
# component falls (DROPPED: grasped again where it fell, level 1; a repair fetches it anew when
# that fails).
faults:
  - {type: DROP_IN_TRANSIT, behaviour_step: 1500, params: {delay: 5.0}}
