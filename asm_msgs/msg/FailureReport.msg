# What the executive learned from a failed step (the step index travels beside it).

# Sub-tasks of an AssembleComponent step, and the behaviours they are made of.
string RETRIEVE_COMPONENT=RetrieveComponent
string BRACE_STRUCTURE=BraceStructure
string REPOSITION_STRUCTURE=RepositionStructure
string INSTALL_COMPONENT=InstallComponent
string GOTO=Goto
string ALIGN=Align
string MANIPULATE=Manipulate

string subtask                 # the failing sub-task (constants above; "" when unknown)
string behaviour               # the failing behaviour: Goto, Align, Manipulate, Brace, Reposition,
                               # ReturnComponent, ReleaseBrace ("" when unknown)
string failure                 # the behaviour's failure type (e.g. BLOCKED, STALLED, LOST_MARKER)
bool robot_pose_known          # false: the robot is taken to stand where the step started
geometry_msgs/Pose robot_pose  # where the robot stopped (`world`)
bool carrying                  # the robot holds the step's component
float64 progress               # fraction of the sub-task done when it failed, 0 .. 1
Obstacle[] obstacles           # obstacles observed (new knowledge, kept for later requests)
geometry_msgs/Vector3 structure_offset  # where the structure stands: moved by (x, y) from the
                               # goal's placement by the last RepositionStructure (`world`, m; z
                               # unused; at most the crane's max_reposition): the repaired drives
                               # are planned round it there (zero: at the placement)
