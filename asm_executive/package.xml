<?xml version="1.0"?>
<package format="2">
  <name>asm_executive</name>
  <version>0.1.0</version>
  <description>
    Task-tree executive for robotic assembly. asm_executive_core is ROS-free: stateful task
    nodes with TDL-style failure handlers, the structure-assembly template, the recovery levels
    (contingency, repair, re-plan, operator), world-state bookkeeping and progress files.
  </description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>yaml-cpp</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>asm_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>asm_planner</test_depend>
  <test_depend>gtest</test_depend>
</package>
