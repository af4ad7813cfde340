<?xml version="1.0"?>
<package format="2">
  <name>asm_sim</name>
  <version>0.1.0</version>
  <description>
    asm simulator: asm_sim_core (ROS-free; Bullet collision world, Eigen) simulates the room, the
    components, a skid-steer ATRV-2 mobile manipulator, the overhead crane, visual markers and
    injected faults, stepped with an injected time step. The ROS node comes next (issue 6).
  </description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <!-- asm_sim_core reads goal files through asm_planner_core only (never its ROS parts) -->
  <depend>asm_planner</depend>
  <depend>bullet</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
</package>
