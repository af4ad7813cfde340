# The wheels stop for 14 s at behaviour step 2500 (50 simulated s of behaviours): STALLED;
# retries; then repair / re-plan once they turn again.
faults:
  - {type: WHEEL_STALL, behaviour_step: 2500, duration: 14.0}
