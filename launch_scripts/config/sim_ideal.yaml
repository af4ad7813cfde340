# asm_sim overrides (sim_node ~config): no wheel slip at all (odometry = truth), with the whole
# loop's look-ahead margin and path rule (see sim_default.yaml). The fault tests use it, so that
# the recovery they see is the injected fault's, not drift's.
config: {slip_bias_std: 0.0, slip_noise_std: 0.0, turn_slip: 0.0, stop_margin: 0.03, corner_angle: 0.2, rejoin_distance: 0.0}
