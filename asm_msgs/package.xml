<?xml version="1.0"?>
<package format="2">
  <name>asm_msgs</name>
  <version>0.1.0</version>
  <description>
    asm interfaces: the planner's messages (plans, steps, setup tasks, failure reports, typed
    outcomes) and services (PlanAssembly, RepairStep, Replan, GetGraphStats), the behaviour actions (Goto,
    Align, Manipulate, Brace, Reposition), AssembleStructure, the task tree and operator messages. Every interface
    between asm nodes lives here.
  </description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
