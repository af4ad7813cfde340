# asm_sim overrides (sim_node ~config): no wheel slip at all (odometry = truth). For finding
# out which failures are not drift.
config: {slip_bias_std: 0.0, slip_noise_std: 0.0, turn_slip: 0.0}
