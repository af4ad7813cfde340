# The wheels stop for 14 s at sim step 2500 (STALLED; retries; then repair / re-plan once they turn again).
faults:
  - {type: WHEEL_STALL, step: 2500, duration: 14.0}
