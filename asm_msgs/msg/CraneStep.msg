# Crane parameters of an assembly step: BraceStructure or RepositionStructure.

bool needed                    # false: the step has no such sub-task (the rest is unused)
string component_id            # the component the crane holds (the hanging beam)
int32 component                # its index (-1 when not needed)
geometry_msgs/Pose hook        # where the hook holds it, `world` frame (z: the held component's installed height)
float64 dx                     # RepositionStructure: translation of the braced structure (m, world x)
float64 dy                     # RepositionStructure: translation (m, world y)
