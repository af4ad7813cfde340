# executive_node overrides for running against asm_sim (loaded by assemble.launch after
# asm_executive/config/executive.yaml). Each value says why the simulator needs it.

# At a storage slot only the component's own face looks at the camera: the simulator's Align
# (2 markers needed) cannot succeed there. The grasp tolerates the drift (0.3 m / 0.35 rad), and
# InstallComponent's Align corrects the odometry before the install.
align_before_grasp: true
# The simulator's time (s) is the executive's time: a planner call of several wall seconds is
# short in sim time only when the sim idles at real time (idle_real_time_factor 1), so these stay.
planner_timeout: 10.0
# Wall seconds of a re-plan (and of a first plan whose goal gives none). A four-square re-plan
# from an early state is a search as large as the first plan (40-70 s on a 2-core machine);
# with planner_node's ~replan_base_fallback_after 0.5 the base-graph method gets the second
# half. A box dropped in the corridor north of the storage needed about 85 s (60 s: timed out
# or not, depending on the machine's load), and in session 19 120 s did or did not suffice for
# another. assemble.launch therefore gives re-plans a deterministic limit (planner_node
# ~replan_max_evaluations 60000: about 270 s on an idle 2-core machine); this is only the guard.
plan_time_limit: 480.0
