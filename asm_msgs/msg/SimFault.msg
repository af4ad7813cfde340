# One fault injected into asm_sim (over LCM), as the simulator sees it (part of SimFaultStatus).
int32 id                     # fault id (order of injection)
string type                  # TRANSIENT_OBSTACLE, ..., ESTOP
string target                # component id ("" for whatever the behaviour handles)
string trigger               # NOW, AT_STEP:N, NEXT_BEHAVIOUR:kind, AFTER_TIME:s
float64 injected             # simulated time of injection (s)
bool fired
bool applied                 # its effect changed the world
bool expired                 # its effect is over (or it was consumed)
float64 fire_time            # simulated time it fired (s)
string effect                # what it changed
