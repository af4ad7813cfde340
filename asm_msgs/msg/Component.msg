# One component of the goal structure.

uint8 NODE=0
uint8 BEAM=1

int32 index                    # 0 .. n-1: nodes first (goal-file order), then beams
string id                      # the goal file's id (e.g. "n0_0", "bx0_0")
uint8 kind                     # NODE or BEAM
string[] ends                  # BEAM: the ids of its two end nodes; NODE: empty
geometry_msgs/Pose pose        # installed pose in the `world` frame (box centre; yaw about z)
geometry_msgs/Vector3 size     # box edge lengths (m): x along the yaw (a beam's length), y, z
geometry_msgs/Pose storage     # its storage slot in `world` (on the floor, z = 0)
geometry_msgs/Pose pick        # where the robot base stands to grasp it at the slot (`world`)
geometry_msgs/Pose[] approaches  # where the robot base may stand to install it (`world`)
