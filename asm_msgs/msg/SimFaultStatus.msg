# asm_sim's faults (topic sim/faults, latched; published when a fault is injected, fires or ends).
Header header                # stamp: simulated time
bool estop                   # an emergency stop holds the robots
SimFault[] faults            # every fault injected so far
