<?xml version="1.0"?>
<package format="2">
  <name>asm_msgs</name>
  <version>0.1.0</version>
  <description>asm: asm_msgs (placeholder until its issue lands; builds and claims nothing).</description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
