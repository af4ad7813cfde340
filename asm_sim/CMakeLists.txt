cmake_minimum_required(VERSION 3.0.2)
project(asm_sim)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# asm_sim_core and asm_sim_faults are ROS-free; only sim_node links ROS. asm_planner is consumed
# through its core library target (its exported catkin dependencies are ROS packages that the
# simulator libraries must not link).
find_package(catkin REQUIRED COMPONENTS roscpp actionlib tf2_ros asm_msgs geometry_msgs
  visualization_msgs rosgraph_msgs std_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
# CMake's own FindBullet module (Bullet's CONFIG file has broken relative paths); single precision.
find_package(Bullet REQUIRED)
if(NOT TARGET asm_planner_core)
  message(FATAL_ERROR "asm_sim: build it in the workspace with asm_planner (target asm_planner_core)")
endif()
set(ASM_PLANNER_CORE_INCLUDE_DIRS ${asm_planner_SOURCE_DIR}/include)

# LCM 1.3.1 has no CMake config (PLATFORM.md): find it by hand, generate the C++ types here.
find_program(LCM_GEN lcm-gen)
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp)
find_library(LCM_LIBRARY lcm)
if(NOT LCM_GEN OR NOT LCM_INCLUDE_DIR OR NOT LCM_LIBRARY)
  message(FATAL_ERROR "asm_sim: LCM not found (lcm-gen: ${LCM_GEN}, lcm/lcm-cpp.hpp: "
    "${LCM_INCLUDE_DIR}, liblcm: ${LCM_LIBRARY}); install liblcm-dev liblcm-bin")
endif()
set(ASM_LCM_TYPES fault_command_t fault_record_t fault_status_t)
set(ASM_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/lcm_gen)
set(ASM_LCM_SOURCES)
set(ASM_LCM_HEADERS)
foreach(t ${ASM_LCM_TYPES})
  list(APPEND ASM_LCM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${t}.lcm)
  list(APPEND ASM_LCM_HEADERS ${ASM_LCM_GEN_DIR}/asm_lcm/${t}.hpp)
endforeach()
add_custom_command(OUTPUT ${ASM_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ASM_LCM_GEN_DIR}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${ASM_LCM_GEN_DIR} ${ASM_LCM_SOURCES}
  DEPENDS ${ASM_LCM_SOURCES}
  COMMENT "lcm-gen --cpp: asm_sim/lcm/*.lcm")
add_custom_target(asm_sim_lcm_types DEPENDS ${ASM_LCM_HEADERS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asm_sim_core asm_sim_faults
  CATKIN_DEPENDS roscpp actionlib tf2_ros asm_msgs geometry_msgs visualization_msgs rosgraph_msgs std_msgs
)

add_library(asm_sim_core
  src/collision_world.cpp
  src/sim_world.cpp
  src/base_motion.cpp
  src/base_drive.cpp
  src/manipulation.cpp
  src/faults.cpp
  src/plan_requests.cpp
  src/lockstep.cpp
)
target_include_directories(asm_sim_core PUBLIC include ${ASM_PLANNER_CORE_INCLUDE_DIRS})
target_include_directories(asm_sim_core SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(asm_sim_core asm_planner_core ${BULLET_LIBRARIES} Eigen3::Eigen)

# The LCM fault channel without transport (conversions, validation, schedules, CLI), ROS-free,
# and the ROS-free parts of what sim_node reports.
add_library(asm_sim_faults
  src/fault_io.cpp
  src/fault_schedule.cpp
  src/sim_report.cpp
)
add_dependencies(asm_sim_faults asm_sim_lcm_types)
target_include_directories(asm_sim_faults PUBLIC include)
# SYSTEM: the generated headers warn (-Wmaybe-uninitialized in decode).
target_include_directories(asm_sim_faults SYSTEM PUBLIC ${ASM_LCM_GEN_DIR} ${LCM_INCLUDE_DIR})
target_link_libraries(asm_sim_faults asm_sim_core ${YAML_CPP_LIBRARIES})

# rosrun asm_sim sim_node (node name sim): the ROS shell.
add_executable(sim_node src/sim_node.cpp src/sim_ros.cpp)
add_dependencies(sim_node asm_sim_lcm_types ${catkin_EXPORTED_TARGETS})
target_include_directories(sim_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim_node asm_sim_faults ${LCM_LIBRARY} ${catkin_LIBRARIES})

# rosrun asm_sim inject_fault: faults over LCM (no ROS).
add_executable(inject_fault src/inject_fault.cpp)
add_dependencies(inject_fault asm_sim_lcm_types)
target_link_libraries(inject_fault asm_sim_faults ${LCM_LIBRARY})

# rosrun asm_sim benchmark_sim: the real-time factor of a scripted assembly (not a test).
add_executable(benchmark_sim src/benchmark_sim.cpp)
target_link_libraries(benchmark_sim asm_sim_core)
target_compile_definitions(benchmark_sim PRIVATE
  ASM_PLANNER_SCENARIOS="${asm_planner_SOURCE_DIR}/scenarios")

# gtest units, ROS-free.
if(CATKIN_ENABLE_TESTING)
  set(ASM_SIM_TEST_DEFS ASM_PLANNER_SCENARIOS="${asm_planner_SOURCE_DIR}/scenarios")
  foreach(t test_sim_motion test_sim_manipulation test_sim_faults)
    catkin_add_gtest(${t} test/${t}.cpp test/sim_fixture.cpp)
    target_link_libraries(${t} asm_sim_core ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(${t} PRIVATE ${ASM_SIM_TEST_DEFS})
  endforeach()
  catkin_add_gtest(test_sim_lockstep test/test_sim_lockstep.cpp)
  target_link_libraries(test_sim_lockstep asm_sim_core ${GTEST_MAIN_LIBRARIES})
  catkin_add_gtest(test_fault_io test/test_fault_io.cpp)
  target_link_libraries(test_fault_io asm_sim_faults ${GTEST_MAIN_LIBRARIES})
  # lcm-gen's decode() reads msg_hash through a pointer GCC cannot follow.
  target_compile_options(test_fault_io PRIVATE -Wno-maybe-uninitialized)
  target_compile_definitions(test_fault_io PRIVATE ${ASM_SIM_TEST_DEFS}
    ASM_SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config")

  # rostests of sim_node (Python drivers with rospy / actionlib; faults over udpm ttl=0).
  find_package(rostest REQUIRED)
  foreach(t sim_actions sim_faults sim_pause)
    add_rostest(test/${t}.test DEPENDENCIES sim_node inject_fault)
  endforeach()
endif()
