# How often each recovery level of the executive was invoked (asm_executive::RecoveryCounters).

int32 contingency            # level 1: behaviour retries
int32 repair                 # level 2: planner repair requests
int32 repair_succeeded
int32 replan                 # level 3: planner re-plan requests
int32 replan_succeeded
int32 operator_requests      # level 4: operator decisions asked for
string last_failure          # the failure the latest recovery acted on ("" before the first)
