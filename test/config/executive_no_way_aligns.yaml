# The loop's executive overrides (launch_scripts/config/executive_sim.yaml) without the optional
# Aligns on the way: fault_markers_occluded's "next Align" is then a mandatory one, whose
# failure is retried (the contingency level the test checks).
align_before_grasp: true
planner_timeout: 10.0
plan_time_limit: 60.0
align_interval: 0.0
pre_align_distance: 0.0
