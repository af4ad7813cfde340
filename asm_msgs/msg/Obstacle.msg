# A box obstacle standing on the floor (an obstacle observed during execution).

string id                      # a name for messages ("" gets "observed_<n>")
geometry_msgs/Pose pose        # centre of its footprint in `world` (z ignored; yaw about z)
geometry_msgs/Vector3 size     # x, y: footprint edge lengths before rotation (m, > 0); z: height (<= 0: 1 m)
