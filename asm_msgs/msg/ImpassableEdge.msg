# An assembly-graph edge the planner must not use: installing `component` into `state`.

string[] state                 # ids of the components installed in the source state
string component               # id of the component the edge installs
int32 approach                 # the approach pose index, or -1 for every approach
