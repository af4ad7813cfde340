# asm_sim overrides (sim_node ~config) for the whole loop: none (the simulator's own drift).
config: {}
