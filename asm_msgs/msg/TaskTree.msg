# The executive's task tree, published on executive/task_tree at every change (and at ~2 Hz).

std_msgs/Header header
string plan_id               # the plan the tree runs (the planner's id)
TaskNode[] nodes             # depth-first pre-order; empty when no assembly is loaded
string[] installed           # ids installed now
string carried               # id the robot holds ("" for none)
string braced                # id the crane braces ("" for none)
RecoveryCounts recoveries
