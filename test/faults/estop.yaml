# An emergency stop at behaviour step 2000 (40 simulated s of behaviours) for good: ESTOP goes straight to the operator (level 4),
# which the test answers RETRY after clearing it. Unrecoverable without the operator.
faults:
  - {type: ESTOP, behaviour_step: 2000}
