# The demo's fault schedule (launch_scripts/demo.sh; asm_sim/README.md "Fault schedules"):
# one fault for each automatic recovery level on the four-square lattice.
faults:
  # Level 1 (contingency retry): a box 1 m ahead on the first Goto's path, gone after 3 s: that
  # Goto ends BLOCKED, its retry succeeds.
  - {type: TRANSIENT_OBSTACLE, next: goto, duration: 3.0, params: {distance: 1.0}}
  # Level 2 (repair): from behaviour step 4400 (88 simulated s of behaviours; planning and
  # idling do not count, so every run with the same sim seed meets it at the same moment) a box
  # stands for good in the first cell of the structure, where later drives to the east cell's approach poses pass: their retries are
  # BLOCKED, the planner repairs the step round the reported obstacle.
  - {type: PERMANENT_OBSTACLE, behaviour_step: 4400, params: {x: 4.44, y: 14.05, size: 0.3}}
  # Level 3 (re-plan with setup tasks): from behaviour step 73000 (1460 s, about two thirds through)
  # the wheels stall for 40 s. The retries and both repairs of the step run out while the base
  # is stuck; the re-plan starts with its setup tasks (ReleaseBrace, ReturnComponent when
  # carrying) and goes on. (30 s, as until session 31, no longer outlasted the second repair:
  # the demo ended with no re-plan. 35-40 s give one with sim seed 0, 45 two; the rostest
  # demo_schedule checks every level.)
  - {type: WHEEL_STALL, behaviour_step: 73000, duration: 40.0}
