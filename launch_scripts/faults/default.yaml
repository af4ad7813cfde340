# The demo's fault schedule (launch_scripts/demo.sh; asm_sim/README.md "Fault schedules"):
# one fault for each automatic recovery level on the four-square lattice.
faults:
  # Level 1 (contingency retry): a box 1 m ahead at sim step 200 (the first drive), gone after
  # 3 s: that Goto ends BLOCKED, its retry succeeds.
  - {type: TRANSIENT_OBSTACLE, step: 200, duration: 3.0, params: {distance: 1.0}}
  # Level 2 (repair): a box that stays on the path of the drive running at sim step 6000; the
  # retries are BLOCKED, the planner repairs the step round the reported obstacle.
  - {type: PERMANENT_OBSTACLE, step: 6000, params: {distance: 1.2, size: 0.3}}
  # Level 3 (re-plan with setup tasks): from sim step 15000 the wheels stall for 14 s while the
  # robot drives; retries and repair run out while it is stuck, the re-plan returns the carried
  # component first (ReturnComponent) and goes on.
  - {type: WHEEL_STALL, step: 15000, duration: 14.0}
