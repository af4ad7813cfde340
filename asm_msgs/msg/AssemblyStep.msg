# One AssembleComponent step: RetrieveComponent, BraceStructure, RepositionStructure and
# InstallComponent, each made of Goto / Align / Manipulate with these parameters.
# Poses are in the `world` frame unless stated otherwise; planar poses have z = 0 and a yaw.

int32 index                    # 0-based position of the step in its plan
string component_id            # the component this step installs
int32 component                # its index (see Component.index)
int32 approach                 # index of the approach pose used to install it

geometry_msgs/Pose robot_from     # where the robot base stands when the step starts
geometry_msgs/Pose storage        # the component's storage slot
geometry_msgs/Pose approach_pose  # where the robot base stands to install it

string[] source                # ids of the components installed before the step
string[] target                # after the step (source + component_id)

# RetrieveComponent: Goto waypoints from robot_from to the pick pose at the storage slot.
# Empty when the cost model plans no drives (proxy): then drive straight to the pick pose.
geometry_msgs/Pose[] retrieve_path
# InstallComponent: Goto waypoints, carrying the component, from the pick pose to approach_pose
# (empty with the proxy: straight to approach_pose).
geometry_msgs/Pose[] install_path

CraneStep brace                # BraceStructure
CraneStep reposition           # RepositionStructure

int32[] align_markers          # Align: visual marker ids that must be seen
string[] connections           # Manipulate: ids of the installed components the new one joins
# Manipulate: the component's installed pose relative to the structure, in the `structure` frame.
geometry_msgs/Pose install_pose

float64 cost                   # edge cost (metres-equivalent)
float64 drive_to_storage       # RetrieveComponent drive length (m)
float64 drive_to_install       # carrying drive length (m)
float64 manipulation           # grasp + install cost
float64 clearance              # smallest obstacle clearance along the drives (m; 0: unknown)
