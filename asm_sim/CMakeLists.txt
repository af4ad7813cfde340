cmake_minimum_required(VERSION 3.0.2)
project(asm_sim)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# asm_sim_core is ROS-free: catkin is used for the package layout only, and asm_planner is
# consumed through its core library target (its exported catkin dependencies are ROS packages
# that the simulator must not link).
find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
# CMake's own FindBullet module (Bullet's CONFIG file has broken relative paths); single precision.
find_package(Bullet REQUIRED)
if(NOT TARGET asm_planner_core)
  message(FATAL_ERROR "asm_sim: build it in the workspace with asm_planner (target asm_planner_core)")
endif()
set(ASM_PLANNER_CORE_INCLUDE_DIRS ${asm_planner_SOURCE_DIR}/include)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asm_sim_core
)

add_library(asm_sim_core
  src/collision_world.cpp
  src/sim_world.cpp
  src/base_motion.cpp
  src/manipulation.cpp
  src/faults.cpp
  src/plan_requests.cpp
)
target_include_directories(asm_sim_core PUBLIC include ${ASM_PLANNER_CORE_INCLUDE_DIRS})
target_include_directories(asm_sim_core SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(asm_sim_core asm_planner_core ${BULLET_LIBRARIES} Eigen3::Eigen)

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
endif()
