# The typed outcome of a request: a status code and the message that explains it.
# The codes are asm_planner::StatusCode (asm_planner/outcome.h); the values are stable and mean
# the same in every asm package.

uint8 SUCCESS=0          # the request was served
uint8 INFEASIBLE=1       # no plan exists (every candidate edge impassable, or none symbolic)
uint8 INVALID_GOAL=2     # the goal file or its content is malformed (missing file, bad YAML, ...)
uint8 NO_REPAIR=3        # a failed step has no other parameterisation
uint8 IMPASSABLE=4       # an edge was evaluated and cannot be executed
uint8 UNKNOWN_PLAN=5     # the request names a plan id this planner never issued (or forgot)
uint8 INVALID_REQUEST=6  # the request is malformed (bad step index, invalid state, time limit <= 0, ...)
uint8 TIMEOUT=7          # the time limit ran out before an answer

uint8 code               # one of the constants above
string name              # the code's upper-case name ("SUCCESS", "INVALID_GOAL", ...)
string message           # human-readable explanation (for errors: what is wrong and where)
