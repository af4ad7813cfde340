cmake_minimum_required(VERSION 3.0.2)
project(asm_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs actionlib_msgs)

add_message_files(FILES
  Outcome.msg
  Component.msg
  CraneStep.msg
  AssemblyStep.msg
  SetupTask.msg
  PlanStatistics.msg
  AssemblyPlan.msg
  Obstacle.msg
  FailureReport.msg
  ImpassableEdge.msg
  GraphCounts.msg
  BehaviourOutcome.msg
  RecoveryCounts.msg
  TaskNode.msg
  TaskTree.msg
  OperatorRequest.msg
  OperatorDecision.msg
  SimComponentState.msg
  SimConnection.msg
  SimState.msg
  SimFault.msg
  SimFaultStatus.msg
  LockstepStatus.msg
  LockstepGrant.msg
)
add_service_files(FILES
  PlanAssembly.srv
  RepairStep.srv
  Replan.srv
  GetGraphStats.srv
)
# Behaviour actions (served by asm_sim) and the executive's action (REP 144 names).
add_action_files(FILES
  Goto.action
  Align.action
  Manipulate.action
  Brace.action
  Reposition.action
  AssembleStructure.action
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs actionlib_msgs)
