# An example fault campaign for sim_node (rosrun asm_sim inject_fault --schedule THIS_FILE).
# Schema: asm_sim/README.md, "Fault schedules". Every entry is one fault command on ASM_FAULT.
faults:
  # A box appears 1 m ahead of the robot at the start of the next Goto and goes after 4 s:
  # that Goto ends BLOCKED, its retry succeeds.
  - type: TRANSIENT_OBSTACLE
    next: goto
    duration: 4.0
    params: {distance: 1.0, size: 0.4}
  # The next grasp of bx0_0 slips (GRASP_FAILED once).
  - type: GRASP_FAILURE
    target: bx0_0
    next: manipulate
  # The camera's view of n0_0's markers is blocked for 10 s from sim step 2000.
  - type: MARKERS_OCCLUDED
    target: n0_0
    step: 2000
    duration: 10.0
  # The next install is put 8 cm off (MISALIGNED; the component stays MISPLACED).
  - type: MISALIGNED_PLACEMENT
    next: manipulate
    params: {dx: 0.08}
  # 300 simulated seconds after injection: an emergency stop of 5 s.
  - type: ESTOP
    after: 300.0
    duration: 5.0
  # Sent 2 wall seconds after the previous entry: ends any emergency stop at once.
  - type: CLEAR_ESTOP
    delay: 2.0
