<!-- The simulator node (node name sim) on a scenario, optionally with the planner and rviz.
       roslaunch launch_scripts/sim.launch                               # single_square
       roslaunch launch_scripts/sim.launch scenario:=four_square_lattice real_time_factor:=1
       roslaunch launch_scripts/sim.launch planner:=true rviz:=true
     Faults: rosrun asm_sim inject_fault TYPE ... (asm_sim/README.md). Every node of this launch
     runs on the simulated time sim_node publishes on /clock (use_sim_time). -->
<launch>
  <arg name="scenario" default="single_square" doc="a goal file of asm_planner/scenarios, without .yaml"/>
  <arg name="goal_file" default="$(find asm_planner)/scenarios/$(arg scenario).yaml" doc="overrides scenario"/>
  <arg name="seed" default="0"/>
  <arg name="dt" default="0.02" doc="simulation step (s)"/>
  <arg name="real_time_factor" default="0" doc="0: as fast as possible while a behaviour runs"/>
  <arg name="planner" default="false" doc="also start planner_node on the same goal"/>
  <arg name="rviz" default="false"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="asm_sim" type="sim_node" name="sim" output="screen" required="true">
    <param name="goal_file" value="$(arg goal_file)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="dt" value="$(arg dt)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
  </node>
  <node if="$(arg planner)" pkg="asm_planner" type="planner_node" name="planner_node" output="screen">
    <rosparam command="load" file="$(find asm_planner)/config/planner.yaml"/>
    <param name="goal_file" value="$(arg goal_file)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/asm.rviz"/>
</launch>
