<?xml version="1.0"?>
<package format="2">
  <name>asm_sim</name>
  <version>0.1.0</version>
  <description>
    asm simulator: asm_sim_core (ROS-free; Bullet collision world, Eigen) simulates the room, the
    components, a skid-steer ATRV-2 mobile manipulator, the overhead crane, visual markers and
    injected faults, stepped with an injected time step. sim_node serves the behaviour actions
    over it (sim/goto, align, manipulate, brace, reposition) and publishes /clock, tf, state and
    markers; faults arrive over LCM (ASM_FAULT; rosrun asm_sim inject_fault).
  </description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <!-- asm_sim_core reads goal files through asm_planner_core only (never its ROS parts) -->
  <depend>asm_planner</depend>
  <depend>bullet</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>lcm</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>tf2_ros</depend>
  <depend>asm_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
</package>
