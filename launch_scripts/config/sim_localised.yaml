# asm_sim overrides for the whole loop in large rooms: the loop's (sim_default.yaml), plus a
# localiser that fixes the believed pose every 3 m travelled (2 cm of noise; asm_sim/README.md
# "Localiser"). Odometry alone drifts about a metre over the 20-40 m drives of a 6 x 6 lattice's
# room. Use: demo.sh --goal GOAL --sim-config launch_scripts/config/sim_localised.yaml
config: {stop_margin: 0.03, corner_angle: 0.2, rejoin_distance: 0.0, localise_every: 3.0, localise_std: 0.02}
