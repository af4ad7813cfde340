cmake_minimum_required(VERSION 3.0.2)
project(asm_planner)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# The ROS components serve planner_node only; asm_planner_core never links them.
find_package(catkin REQUIRED COMPONENTS roscpp tf2_ros geometry_msgs visualization_msgs asm_msgs std_msgs)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asm_planner_core
  CATKIN_DEPENDS roscpp tf2_ros geometry_msgs visualization_msgs asm_msgs std_msgs
)

include_directories(include)

# ROS-free core: never includes ros/ headers.
add_library(asm_planner_core
  src/outcome.cpp
  src/goal_parser.cpp
  src/goal_reader.cpp
  src/goal_reader_values.cpp
  src/goal_structure.cpp
  src/goal_validate.cpp
  src/goal_writer.cpp
  src/lattice.cpp
  src/assembly_model.cpp
  src/state_table.cpp
  src/assembly_graph.cpp
  src/graph_counter.cpp
  src/cost_models.cpp
  src/assignment.cpp
  src/dead_ends.cpp
  src/search.cpp
  src/search_modes.cpp
  src/search_heuristic.cpp
  src/plan.cpp
  src/plan_io.cpp
  src/plan_validator.cpp
  src/recovery.cpp
  src/svg.cpp
  src/motion_world.cpp
  src/drive_planner.cpp
  src/drive_candidates.cpp
  src/drive_check.cpp
  src/drive_motion.cpp
  src/drive_escape.cpp
  src/drive_lattice.cpp
  src/crane_rules.cpp
  src/motion_cost.cpp
  src/motion_evaluator.cpp
  src/motion_cache_io.cpp
  src/reachability.cpp
  src/reachability_lattice.cpp
  src/file_io.cpp
)
target_include_directories(asm_planner_core SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(asm_planner_core ${YAML_CPP_LIBRARIES} Eigen3::Eigen ${OMPL_LIBRARIES} fcl)

add_library(asm_planner_cli STATIC src/cli_common.cpp src/cli_session.cpp)
target_link_libraries(asm_planner_cli asm_planner_core)
add_executable(plan src/plan_main.cpp)
target_link_libraries(plan asm_planner_cli)
add_executable(repair src/recovery_main.cpp)
target_compile_definitions(repair PRIVATE ASM_RECOVERY_TOOL="repair")
target_link_libraries(repair asm_planner_cli)
add_executable(replan src/recovery_main.cpp)
target_compile_definitions(replan PRIVATE ASM_RECOVERY_TOOL="replan")
target_link_libraries(replan asm_planner_cli)
add_executable(reachable src/reachable_main.cpp)
target_link_libraries(reachable asm_planner_cli)
add_executable(lattice src/lattice_main.cpp)
target_link_libraries(lattice asm_planner_cli)
add_executable(benchmark_graph tools/benchmark_graph.cpp)
target_link_libraries(benchmark_graph asm_planner_core)
add_executable(benchmark_scale tools/benchmark_scale.cpp)
target_link_libraries(benchmark_scale asm_planner_core)
add_executable(benchmark_planning tools/benchmark_planning.cpp)
target_link_libraries(benchmark_planning asm_planner_core)
target_compile_definitions(benchmark_planning PRIVATE
  ASM_PLANNER_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

# The ROS shell: services, markers, frames (ROS is linked here only).
add_executable(planner_node src/planner_node.cpp src/planner_services.cpp src/planner_ros.cpp
                            src/planner_session.cpp)
target_include_directories(planner_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(planner_node asm_planner_core ${catkin_LIBRARIES})
add_dependencies(planner_node ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  set(ASM_TEST_DEFS
    ASM_PLANNER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    ASM_PLANNER_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  catkin_add_gtest(test_goal_parser test/test_goal_parser.cpp)
  target_link_libraries(test_goal_parser asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_goal_parser PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_graph test/test_graph.cpp)
  target_link_libraries(test_graph asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_graph PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_search test/test_search.cpp)
  target_link_libraries(test_search asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_search PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_dead_ends test/test_dead_ends.cpp)
  target_link_libraries(test_dead_ends asm_planner_core ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_scale test/test_scale.cpp)
  target_link_libraries(test_scale asm_planner_core ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_motion test/test_motion.cpp)
  target_link_libraries(test_motion asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_motion PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_motion_world test/test_motion_world.cpp)
  target_link_libraries(test_motion_world asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_motion_world PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_carry_height test/test_carry_height.cpp)
  target_link_libraries(test_carry_height asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_carry_height PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_motion_cache test/test_motion_cache.cpp)
  target_link_libraries(test_motion_cache asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_motion_cache PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_drive_planner test/test_drive_planner.cpp)
  target_link_libraries(test_drive_planner asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_drive_planner PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_drive_simplify test/test_drive_simplify.cpp)
  target_link_libraries(test_drive_simplify asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_drive_simplify PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_sweep_check test/test_sweep_check.cpp)
  target_link_libraries(test_sweep_check asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_sweep_check PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_motion_search test/test_motion_search.cpp)
  target_link_libraries(test_motion_search asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_motion_search PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_recovery test/test_recovery.cpp)
  target_link_libraries(test_recovery asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_recovery PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_return_drive test/test_return_drive.cpp)
  target_link_libraries(test_return_drive asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_return_drive PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_replan_fallback test/test_replan_fallback.cpp)
  target_link_libraries(test_replan_fallback asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_replan_fallback PRIVATE ${ASM_TEST_DEFS})
  catkin_add_gtest(test_reachability test/test_reachability.cpp)
  target_link_libraries(test_reachability asm_planner_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_reachability PRIVATE ${ASM_TEST_DEFS})
  # White box: the lattice search is internal to the core (src/reachability_internal.h).
  catkin_add_gtest(test_lattice_search test/test_lattice_search.cpp)
  target_include_directories(test_lattice_search PRIVATE src)
  target_link_libraries(test_lattice_search asm_planner_core ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_svg test/test_svg.cpp)
  target_link_libraries(test_svg asm_planner_core ${GTEST_MAIN_LIBRARIES})
endif()

# rostest of planner_node (plan / repair / replan round trips, bad requests, markers, frames).
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_planner_node test/planner_node.test test/test_planner_node.cpp
                    test/test_planner_node_requests.cpp)
  target_include_directories(test_planner_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_planner_node asm_planner_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_planner_node PRIVATE
    ASM_PLANNER_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  add_dependencies(test_planner_node ${catkin_EXPORTED_TARGETS} planner_node)
endif()
