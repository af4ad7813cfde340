<!-- The whole loop: planner_node + executive + simulator (+ rviz), on simulated time.
       roslaunch launch_scripts/assemble.launch                                   # four_square_lattice
       roslaunch launch_scripts/assemble.launch scenario:=single_square faults:=$PWD/launch_scripts/faults/default.yaml
       roslaunch launch_scripts/assemble.launch goal_file:=/path/goal.yaml rviz:=true
     The launch starts the nodes; the assembly starts with a goal on /executive/assemble, e.g.
       rostopic pub -1 /executive/assemble/goal asm_msgs/AssembleStructureActionGoal "{goal: {time_limit: 60}}"
     or with `rosrun asm_test run_assembly` (which starts this launch itself, watches the run and
     checks the result). Faults: `faults` (a schedule, asm_sim/README.md "Fault schedules") is sent
     once the simulator is up; by hand: rosrun asm_sim inject_fault TYPE ... -->
<launch>
  <arg name="scenario" default="four_square_lattice" doc="a goal file of asm_planner/scenarios, without .yaml"/>
  <arg name="goal_file" default="$(find asm_planner)/scenarios/$(arg scenario).yaml" doc="overrides scenario"/>
  <arg name="faults" default="" doc="fault schedule YAML sent when the simulator is up ('': none)"/>
  <arg name="rviz" default="false" doc="also start rviz with launch_scripts/asm.rviz"/>
  <arg name="seed" default="0" doc="simulator seed (slip, placement noise)"/>
  <arg name="real_time_factor" default="0" doc="simulator pacing while a behaviour runs (0: as fast as possible)"/>
  <arg name="pause_while_planning" default="true" doc="the simulated clock stands still while the planner answers a request (runs do not depend on how fast it plans)"/>
  <arg name="lockstep" default="true" doc="the simulator steps in lockstep with the executive's ticks (asm_sim/README.md, &quot;Lockstep&quot;): a run with the same seed, faults and plan repeats itself exactly, whatever the machine's load (false: both run on their own, the simulator idling at real time)"/>
  <arg name="cost_model" default="motion" doc="planner edge cost: motion (OMPL drives the robot can follow) or proxy"/>
  <arg name="weight" default="2" doc="planner weighted A* (1: optimal; with the drive margin the four-square search takes 19-25 s at 2 with 2 threads on a 2-core machine)"/>
  <arg name="replan_base_fallback_after" default="0.5" doc="planner: a re-plan without a plan after this fraction of its time limit hands the rest to the base-graph method (a feasible plan fast; 0: off)"/>
  <arg name="replan_escalate_after" default="0.25" doc="planner: a weighted re-plan without a plan after this fraction of the time left restarts with twice the weight (boxes in the storage lanes: the re-plan at weight 2 needs about twice the time it has; 0: off)"/>
  <arg name="replan_max_evaluations" default="60000" doc="planner: a re-plan makes at most this many edge evaluations (cached ones included), then TIMEOUT: the deterministic limit, so that a re-plan's answer does not depend on the machine's load (about 270 s of a four-square re-plan on an idle 2-core machine; 30000, about 120 s, left run 10 of the seed-1 campaign without a plan; executive_sim.yaml's plan_time_limit 480 s is the guard; 0: the time limit alone)"/>
  <arg name="threads" default="2" doc="planner: edges evaluated at once (one thread each; the plan does not depend on it)"/>
  <arg name="clearance_weight" default="5" doc="planner: cost per metre of drive clearance below 0.5 m (roomier drives execute more reliably)"/>
  <arg name="lattice_states" default="0" doc="planner: a drive RRTConnect does not find is looked for by the skid-steer lattice search, at most this many states (0: off; on, the four squares plan 4x faster but their runs complete less often, see asm_planner/README.md)"/>
  <arg name="replan_lattice_states" default="600000" doc="planner: a re-plan that finds no plan tries again with the skid-steer lattice on past observed obstacles (DriveOptions::lattice_observed_only), at most this many states per drive (only when lattice_states is 0; 0: off; session 22: the 50-run campaign completes 47 of 49 with it, 45 without, see asm_planner/README.md)"/>
  <arg name="replan_lattice_time_limit" default="0" doc="planner: s each lattice re-plan may take (0: what is left of the request's time limit, executive_sim.yaml's plan_time_limit 480 s, which bounds the whole re-plan; replan_lattice_max_evaluations is the limit meant to bind first)"/>
  <arg name="replan_lattice_max_evaluations" default="12000" doc="planner: a lattice re-plan makes at most this many edge evaluations (0: replan_max_evaluations). The lattice's evaluations are slow (about 30 ms each), so a wall-clock limit decided its answers: with 150 s, its weight escalated after 19 s and campaign run 31 found no plan where it had before. Runs 6 and 31 found theirs after 660-970 evaluations; escalation comes after 1,500 of 12,000 (about 180 s for the extended half on an idle 2-core machine)"/>
  <arg name="replan_lattice_anywhere" default="true" doc="planner: with replan_lattice_states, a re-plan the lattice past observed obstacles finds no plan for either tries a third time with the lattice anywhere (only with replan_lattice_states > 0), whose drives all keep the margin (none tight against the structure: with those, campaign run 43 lost a beam wedged between two of the structure's; without them it completes), see asm_planner/README.md"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="fault_channel" default="ASM_FAULT" doc="LCM fault channel (unique per run when several runs share a host)"/>
  <arg name="progress_file" default="" doc="executive progress file ('': none)"/>
  <arg name="respawn" default="false" doc="respawn the executive and the planner when they die"/>
  <arg name="operator" default="true" doc="level 4 through the executive's operator topics (false: fail instead)"/>
  <arg name="sim_config" default="$(dirname)/config/sim_default.yaml" doc="simulator overrides (~config/NAME: value)"/>
  <arg name="executive_config" default="$(dirname)/config/executive_sim.yaml" doc="executive overrides for the simulator"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="asm_sim" type="sim_node" name="sim" output="log" required="true">
    <param name="goal_file" value="$(arg goal_file)"/>
    <rosparam command="load" file="$(arg sim_config)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="pause_while_planning" value="$(arg pause_while_planning)"/>
    <param name="planner_busy_topic" value="/planner_node/busy"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_grant_topic" value="/executive/lockstep_grant"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="fault_channel" value="$(arg fault_channel)"/>
    <!-- One square fiducial gives the full pose: a carried component shows the camera one face,
         and the first component of a plan has no installed neighbour to see. -->
    <param name="align_min_visible" value="1"/>
    <!-- The run record's trace of the robot: a state every 0.2 simulated s, however fast. -->
    <param name="state_sim_period" value="0.2"/>
  </node>

  <node pkg="asm_planner" type="planner_node" name="planner_node" output="log" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find asm_planner)/config/planner.yaml"/>
    <param name="goal_file" value="$(arg goal_file)"/>
    <param name="cost_model" value="$(arg cost_model)"/>
    <param name="weight" value="$(arg weight)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="weights/clearance_weight" value="$(arg clearance_weight)"/>
    <param name="drive_margin" value="true"/>
    <param name="lattice_states" value="$(arg lattice_states)"/>
    <param name="replan_base_fallback_after" value="$(arg replan_base_fallback_after)"/>
    <param name="replan_escalate_after" value="$(arg replan_escalate_after)"/>
    <param name="replan_max_evaluations" value="$(arg replan_max_evaluations)"/>
    <param name="replan_lattice_states" value="$(arg replan_lattice_states)"/>
    <param name="replan_lattice_time_limit" value="$(arg replan_lattice_time_limit)"/>
    <param name="replan_lattice_max_evaluations" value="$(arg replan_lattice_max_evaluations)"/>
    <!-- The third try refines the lattice fallback: none without it (planner_node refuses the pair). -->
    <param name="replan_lattice_anywhere" value="$(eval replan_lattice_anywhere and int(replan_lattice_states) > 0)"/>
  </node>

  <node pkg="asm_executive" type="executive_node" name="executive" output="log" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find asm_executive)/config/executive.yaml"/>
    <rosparam command="load" file="$(arg executive_config)"/>
    <param name="progress_file" value="$(arg progress_file)"/>
    <param name="operator" value="$(arg operator)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_status_topic" value="/sim/lockstep_status"/>
  </node>

  <node if="$(eval faults != '')" pkg="asm_test" type="send_faults" name="send_faults" output="screen">
    <param name="schedule" value="$(arg faults)"/>
    <param name="channel" value="$(arg fault_channel)"/>
    <param name="url" value="$(arg lcm_url)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/asm.rviz"/>
</launch>
