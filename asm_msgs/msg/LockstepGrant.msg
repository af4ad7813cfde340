# The executive's answer to a LockstepStatus (topic executive/lockstep_grant): it has ticked at
# the status' time and lets the simulator step on. The simulator first waits until it has
# received the goals and cancels the executive sent (totals since the executive's `session`
# began), so that they take effect at the step they were sent for.
uint32 seq                   # the LockstepStatus seq this answers
uint64 session               # the executive's run (its start, wall ns): the totals restart with it
time until                   # no behaviour running: step until this simulated time
time run_until               # a behaviour running: step until it ends or this simulated time
uint32 goals_sent            # behaviour goal messages the executive sent (total in the session)
uint32 cancels_sent          # cancel messages it sent (total in the session)
