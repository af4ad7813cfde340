# planner_node parameters (private: ~name). Loaded by launch_scripts/planner.launch and the
# rostest; every value here is the node's built-in default. See asm_planner/README.md,
# "Planner node".

# Goal file loaded at start-up (frames and markers are published for it at once). A request may
# bring its own goal instead (PlanAssembly goal_file / goal_yaml). Set by the launch file.
goal_file: ""

# Edge evaluator: "proxy" (straight-line drives; the default until the motion-evaluated lazy
# search is fast enough on the four-square lattice) or "motion" (OMPL drives + FCL checks,
# cached). A PlanAssembly request may choose another (cost_model).
cost_model: proxy

# Graph and search mode: "" takes the goal's planner.graph / planner.search.
graph: ""            # "", base, extended
search: ""           # "", lazy, eager
# When a component counts as internal: "" takes the goal's planner.internal_rule.
internal_rule: ""    # "", unreachable, closed_cell, none
# Weighted A*: plans cost at most `weight` times the optimum (1: optimal). The plan's statistics
# report the proven lower bound (cost_bound). `anytime` repeats the search with smaller weights
# down to 1 while the request's time limit lasts, keeping the best plan. `threads`: the lazy
# motion search evaluates this many edges at once (a fixed number, so plans do not depend on the
# machine).
weight: 1.0
anytime: false
threads: 1
# Re-plans: a weighted run without a plan after this fraction of the time left restarts with
# twice the weight (0: off; ignored with anytime). Off: a 10-run four-square campaign with 0.5
# did no better than without (7 against 8 of 10 complete).
replan_escalate_after: 0.0
# Re-plans drop dead ends: states in which a missing component's every approach has been found
# impassable for good (asm_planner/README.md, "Search"; the lattice fallbacks do not). Campaign
# run 33's re-plan plans in 517 evaluations with it (30,000 ran out without); after an early
# INFEASIBLE the base-graph method gets only its share, so run 40's lattice fallback keeps its time.
replan_dead_ends: true
# Motion: a re-plan that finds no plan is made again with the skid-steer lattice on (at most
# this many collision checks per drive it searches; 0: off), within replan_lattice_time_limit s
# (0: the request's time limit); its lattice paths are used only past observed obstacles
# (DriveOptions::lattice_observed_only). Each lattice re-plan gets at most what is left of the
# request's time limit and replan_lattice_max_evaluations evaluations (0: replan_max_evaluations).
# Off here; the loop (assemble.launch) sets 600000 states, 0 s and 12000 evaluations (session 22:
# campaign runs 6 and 31 then complete; session 23: the budget, not the clock, decides).
replan_lattice_states: 0
replan_lattice_time_limit: 0.0
replan_lattice_max_evaluations: 0
# With replan_lattice_states: a re-plan that the lattice past observed obstacles finds no plan
# for either tries a third time with the lattice anywhere, within what is left of the request's
# time limit. Off here and in the loop (session 23: on campaign runs 37 and 43 its plans' tight
# drives past the pillar failed).
replan_lattice_anywhere: false
# Motion: a ReturnComponent drive (a re-plan's setup) that RRTConnect does not find with any of
# its seeds is looked for by the skid-steer lattice, at most this many collision checks (0:
# off): without it the carried component stays in the gripper when the operator is asked.
return_lattice_states: 2000000
# Motion: drives keep 8 cm of clearance round the robot and the carried component between their
# docking segments (for a base that does not track paths exactly; fewer feasible drives).
drive_margin: false
# Seed of every random choice (tie-breaking, drive sampling): -1 takes the goal's planner.seed.
seed: -1

# Time limits. Every PlanAssembly / Replan request carries its own time_limit (s), which must be
# > 0; requests above max_time_limit are refused (INVALID_REQUEST).
max_time_limit: 600.0
# Re-plans: the deterministic limit, at most this many edge evaluations (cached ones included;
# the lattice re-plan has its own as many), then TIMEOUT; escalation and the base-graph fallback
# take their fractions of it as of the time limit. With the request's time limit well beyond
# what this takes, a re-plan's answer does not depend on the machine's speed or load. 0: none
# (the request's time limit alone).
replan_max_evaluations: 0
# GetGraphStats with count: most states the counter may visit before it answers TIMEOUT.
count_max_states: 5000000

# Plans kept for RepairStep / Replan (oldest forgotten first: then UNKNOWN_PLAN).
max_plans: 100

# Cost weights (metres-equivalent).
weights:
  manipulation_cost: -1.0  # per installation; -1 takes the goal's planner.manipulation_cost
  # Motion cost model only:
  clearance_soft: 0.5      # drives with less obstacle clearance than this (m) are penalised
  clearance_weight: 1.0    # penalty per metre of clearance below clearance_soft
  brace_cost: 1.0          # added when a step needs BraceStructure
  reposition_cost: 1.0     # added when a step needs RepositionStructure
  misalignment: 0.01       # closing-joint misalignment per metre of closing beam (RepositionStructure)

# Publish the latched MarkerArray on ~markers.
publish_markers: true
