<?xml version="1.0"?>
<package format="2">
  <name>asm_test</name>
  <version>0.1.0</version>
  <description>asm: end-to-end proof. The run harness (run_assembly), the random campaign, the
    run pictures, and rostests of the whole loop (simulator, planner, executive, faults).</description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>asm_msgs</depend>
  <exec_depend>asm_planner</exec_depend>
  <exec_depend>asm_executive</exec_depend>
  <exec_depend>asm_sim</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <test_depend>rostest</test_depend>
</package>
