# An emergency stop at sim step 2000 for good: ESTOP goes straight to the operator (level 4),
# which the test answers RETRY after clearing it. Unrecoverable without the operator.
faults:
  - {type: ESTOP, step: 2000}
