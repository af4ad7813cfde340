# asm_sim overrides (sim_node ~config) for the whole loop, with the simulator's own drift:
# - stop_margin 3 cm instead of 10 cm: the planner's drives are collision-free (checked every
#   4 cm of footprint motion) but keep no extra clearance, so the default look-ahead margin stops
#   the base short of poses the plan reaches by design (next to the component it installs);
# - rejoin_distance 0: a retried Goto starts again from the first waypoint. Rejoining the path
#   at the nearest segment (the simulator's default, 0.5 m) is the better rule in general, but
#   on single_square it turns a recoverable BLOCKED into an unrecoverable one today (see the
#   README's status); to be revisited with planner-side drive clearance.
config: {stop_margin: 0.03, rejoin_distance: 0.0}
