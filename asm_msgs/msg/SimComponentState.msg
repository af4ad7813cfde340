# One component in asm_sim's simulated world (part of SimState).
uint8 STORED=0               # in (or nudged within) its storage slot
uint8 CARRIED=1              # held by the mobile manipulator
uint8 INSTALLED=2            # at its pose in the structure, connected
uint8 MISPLACED=3            # put down beyond the install tolerance
uint8 DROPPED=4              # lying on the floor where it fell

string id
int32 index                  # the planner's numbering
uint8 location               # one of the constants above
string location_name         # its name ("STORED", ...)
geometry_msgs/Pose pose      # box centre in `world` (yaw about z)
geometry_msgs/Vector3 size   # box edge lengths (m)
