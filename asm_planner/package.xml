<?xml version="1.0"?>
<package format="2">
  <name>asm_planner</name>
  <version>0.1.0</version>
  <description>
    Assembly planner: goal files, assembly graphs (base and extended), A* search, plan validation.
    asm_planner_core is ROS-free; the CLIs (plan, repair, replan, lattice) and planner_node (the
    plan / repair / replan / graph_stats services, rviz markers, static frames) are thin shells over it.
  </description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <!-- planner_node only (asm_planner_core is ROS-free) -->
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>asm_msgs</depend>
  <depend>std_msgs</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
</package>
