# Level 4 (sliding autonomy): the executive asks the operator to decide. Published latched on
# executive/operator_request; answered on executive/operator_decision with the same request_id.
# A request with request_id 0 and `withdrawn` set means: no decision is wanted any more.

std_msgs/Header header
int32 request_id             # increases with every request (> 0)
bool withdrawn               # the request was withdrawn (the assembly was halted or finished)
string reason                # why the operator is asked
string failure               # the failure type name (BLOCKED, ...)
string failure_description   # the failure with its context
string[] history             # what the recovery levels tried, oldest first
int32 step                   # the failed step (0-based; -1: a setup task failed)
string component_id
string[] installed           # ids installed now
string carried               # id the robot holds ("" for none)
string braced                # id the crane braces ("" for none)
bool robot_pose_known
geometry_msgs/Pose2D robot_pose
