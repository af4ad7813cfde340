# The typed outcome of one behaviour action (Goto, Align, Manipulate, Brace, Reposition).
# The failure codes are asm_executive's FailureType names (asm_executive/failure.h); an action
# server sets the goal SUCCEEDED with code SUCCESS, and ABORTED with one of the failure codes.

uint8 SUCCESS=0
uint8 BLOCKED=1              # Goto: the path is blocked (an obstacle ahead)
uint8 STALLED=2              # Goto: no progress (wheel slip, drift)
uint8 MARKERS_NOT_VISIBLE=3  # Align: required markers not in view
uint8 GRASP_FAILED=4         # Manipulate: the grasp did not close on the component
uint8 MISALIGNED=5           # Align / Manipulate: residual error above tolerance
uint8 BRACE_FAILED=6         # Brace: the crane could not hold (or let go)
uint8 REPOSITION_FAILED=7    # Reposition: the crane could not move the structure
uint8 CONNECTION_FAILED=8    # Manipulate: a connection was not made
uint8 COLLISION_STOP=9       # any motion: stopped to avoid an impending collision
uint8 TIMEOUT=10             # the server's own time limit ran out
uint8 PREEMPTED=11           # the server was preempted by someone else
uint8 DROPPED=12             # the carried component was dropped
uint8 ESTOP=13               # emergency stop

uint8 code                   # one of the constants above
string name                  # the code's upper-case name ("SUCCESS", "BLOCKED", ...)
string message               # human-readable explanation
