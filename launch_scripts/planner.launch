<!-- The planner node on a scenario of asm_planner/scenarios (or any goal file), optionally with rviz.
       roslaunch launch_scripts/planner.launch                           # four_square_lattice
       roslaunch launch_scripts/planner.launch scenario:=single_square rviz:=true
       roslaunch launch_scripts/planner.launch goal_file:=/path/goal.yaml cost_model:=motion
     Parameters: asm_planner/config/planner.yaml (documented there and in asm_planner/README.md). -->
<launch>
  <arg name="scenario" default="four_square_lattice" doc="a goal file of asm_planner/scenarios, without .yaml"/>
  <arg name="goal_file" default="$(find asm_planner)/scenarios/$(arg scenario).yaml" doc="overrides scenario"/>
  <arg name="cost_model" default="proxy" doc="proxy or motion"/>
  <arg name="rviz" default="false" doc="also start rviz with launch_scripts/asm.rviz (needs the rviz package)"/>

  <node pkg="asm_planner" type="planner_node" name="planner_node" output="screen">
    <rosparam command="load" file="$(find asm_planner)/config/planner.yaml"/>
    <param name="goal_file" value="$(arg goal_file)"/>
    <param name="cost_model" value="$(arg cost_model)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/asm.rviz"/>
</launch>
