<?xml version="1.0"?>
<package format="2">
  <name>asm_test</name>
  <version>0.1.0</version>
  <description>asm: end-to-end integration tests (rostests). Empty until the whole loop lands.</description>
  <maintainer email="maintainers@asm-robotics.org">asm maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
