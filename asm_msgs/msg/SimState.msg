# The simulated world of asm_sim's sim_node (topic sim/state, latched).
Header header                # stamp: simulated time; frame_id: world
int64 step                   # sim steps so far
geometry_msgs/Pose2D true_pose   # ground truth of the base (`sim/base_link`)
geometry_msgs/Pose2D odom_pose   # where the robot believes it is (`base_link`)
string carried               # id of the component the gripper holds ("" for none)
string braced                # id of the component the crane holds ("" for none)
geometry_msgs/Pose2D structure   # the structure's placement, moved by repositions (`sim/structure`)
SimComponentState[] components
SimConnection[] connections  # in the order made
string behaviour             # current or last behaviour: goto, align, manipulate, brace, reposition ("none")
string behaviour_status      # IDLE, RUNNING, SUCCEEDED, FAILED
BehaviourOutcome outcome     # its code when done (SUCCESS while running)
float64 progress             # 0 .. 1
bool estop                   # an emergency stop holds the robots
