# asm_sim overrides (sim_node ~config) for the whole loop, with the simulator's own drift:
# - stop_margin 3 cm instead of 10 cm: the planner's drives keep 8 cm of clearance only away
#   from their ends (planner_node ~drive_margin), so the default look-ahead margin stops the base
#   short of poses the plan reaches by design (next to the component it installs);
# - corner_angle 0.2 rad instead of 1: the planner's skid-steer paths turn in place at every
#   waypoint (the clearances were checked for that), so the base does not round corners;
# - rejoin_distance 0: a retried Goto starts again from the first waypoint. Rejoining the path
#   at the nearest segment (the simulator's default, 0.5 m) is the better rule in general, but
#   on single_square it turns a recoverable BLOCKED into an unrecoverable one today (see the
#   README's status).
# - localise_every 3 m: a localiser's pose fix (2 cm of noise) every 3 m travelled, as a base
#   running AMCL on the room's walls has (asm_sim/README.md "Localiser"). Odometry alone drifts
#   about a metre over the 20-40 m drives of a 6 x 6 lattice's room; Align still corrects the
#   last few centimetres before every grasp and install.
config: {stop_margin: 0.03, corner_angle: 0.2, rejoin_distance: 0.0, localise_every: 3.0}
