# asm_sim's lockstep turn (topic sim/lockstep_status, latched): the simulator has stopped at
# `stamp` and steps again only on a LockstepGrant that answers `seq` (asm_sim/README.md,
# "Lockstep").
uint32 seq                   # this stop; a grant must carry it
time stamp                   # simulated time of the stop (/clock was published first)
uint64 step                  # step(dt) calls so far
bool behaviour_running       # a behaviour goal is active
uint32 goals_received        # behaviour goal messages received so far (every sim/*/goal topic)
uint32 cancels_received      # cancel messages received so far (every sim/*/cancel topic)
uint32 results               # behaviour result messages published since the previous stop
# The steps since the previous stop were not all granted (the first stop for an executive, or
# stepping on freely after ~lockstep_timeout): results may have gone to no one, so the
# executive does not wait for `results` before it ticks.
bool stepped_freely
