# asm_sim's lockstep turn (topic sim/lockstep_status, latched): the simulator has stopped at
# `stamp` and steps again only on a LockstepGrant that answers `seq` (asm_sim/README.md,
# "Lockstep"). The counts are totals since the simulator started.
uint32 seq                   # this stop; a grant must carry it
time stamp                   # simulated time of the stop (/clock was published first)
uint64 step                  # step(dt) calls so far
bool behaviour_running       # a behaviour goal is active
uint32 goals_received        # behaviour goal messages received (every sim/*/goal topic)
uint32 cancels_received      # cancel messages received (every sim/*/cancel topic)
uint32 results_sent          # behaviour result messages published
