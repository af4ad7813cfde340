# Size of a goal's assembly graphs (counting mode; traces by dynamic programming, never enumerated).

int32 components
int32 approach_positions       # K: approach poses per component (extended graph)
uint64 vertices                # base graph: valid partial structures reachable from the goal
uint64 edges                   # base graph: installation steps between them
float64 traces                 # base graph: start-to-goal sequences
uint64 ext_vertices            # extended graph: (structure state, robot position) pairs
uint64 ext_edges
float64 ext_traces
float64 count_time             # wall time of the count (s)
