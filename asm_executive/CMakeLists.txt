cmake_minimum_required(VERSION 3.0.2)
project(asm_executive)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asm_executive_core
)

include_directories(include)

# ROS-free core: never includes ros/ headers, never links planner code.
add_library(asm_executive_core
  src/types.cpp
  src/task.cpp
  src/handlers.cpp
  src/behaviour.cpp
  src/config.cpp
  src/recovery_handlers.cpp
  src/assembly_tasks.cpp
  src/task_template.cpp
  src/snapshot.cpp
  src/progress.cpp
  src/executive.cpp
)
target_link_libraries(asm_executive_core ${YAML_CPP_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  foreach(t test_task_tree test_task_template test_executive_recovery)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} asm_executive_core ${GTEST_MAIN_LIBRARIES})
  endforeach()
endif()
