# The first grasp slips (GRASP_FAILED once; the retry succeeds).
faults:
  - {type: GRASP_FAILURE, next: manipulate}
