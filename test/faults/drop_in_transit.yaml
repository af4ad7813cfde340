# 5 s after behaviour step 1500 (30 simulated s of behaviours), once the robot carries, the
# component falls; 8 s after it, carrying again, it falls once more (DROPPED twice: each time
# grasped again where it fell, level 1; a component not picked up where it fell goes to the
# operator).
faults:
  - {type: DROP_IN_TRANSIT, behaviour_step: 1500, params: {delay: 5.0}}
  - {type: DROP_IN_TRANSIT, behaviour_step: 1500, params: {delay: 8.0}}
