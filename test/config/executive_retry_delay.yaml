# The loop's executive overrides (launch_scripts/config/executive_sim.yaml) with a level-1 retry
# that waits 8 s: fault_transient_obstacle's box stands 12 s from the first Goto's start, and the
# base (backing out, turning, driving) meets it 6-8 s in; the retry then starts after the box
# is gone, whatever the timing of the run (the retry is the level the test checks).
align_before_grasp: true
planner_timeout: 10.0
plan_time_limit: 60.0
retry_delay: 8.0
