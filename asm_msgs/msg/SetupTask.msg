# A setup task that returns the robots to a clean state before a re-planned sequence.

# Task types (a string constant cannot carry a trailing comment: its value is the rest of the line).
# RETURN_COMPONENT: drive the carried component back and put it down in its slot.
string RETURN_COMPONENT=ReturnComponent
# RELEASE_BRACE: the crane lets go of the braced component.
string RELEASE_BRACE=ReleaseBrace

string type                    # RETURN_COMPONENT or RELEASE_BRACE
string component_id            # the carried / braced component
int32 component                # its index
geometry_msgs/Pose[] path      # RETURN_COMPONENT: Goto waypoints to the pick pose (`world`)
geometry_msgs/Pose slot        # RETURN_COMPONENT: where it is put down (`world`)
float64 cost                   # metres-equivalent
