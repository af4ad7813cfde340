cmake_minimum_required(VERSION 3.0.2)
project(asm_executive)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp actionlib asm_msgs)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asm_executive_core
  CATKIN_DEPENDS roscpp actionlib asm_msgs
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
  src/task_template_contingency.cpp
  src/snapshot.cpp
  src/progress.cpp
  src/executive.cpp
  src/lockstep.cpp
)
target_link_libraries(asm_executive_core ${YAML_CPP_LIBRARIES})

# The ROS shell: the only code here that includes ros/ headers.
add_executable(executive_node
  src/executive_node.cpp
  src/ros_behaviours.cpp
  src/ros_config.cpp
  src/ros_conversions.cpp
  src/ros_operator.cpp
  src/ros_planner.cpp
)
target_include_directories(executive_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(executive_node asm_executive_core ${catkin_LIBRARIES})
add_dependencies(executive_node ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/operator scripts/show_tree
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS executive_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t test_task_tree test_task_template test_task_template_docking test_executive_recovery
            test_executive_contingency test_executive_safe_state test_in_flight test_executive_lockstep)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_link_libraries(${t} asm_executive_core ${GTEST_MAIN_LIBRARIES})
  endforeach()
  # ROS shell: fake behaviour servers + the real planner_node + executive_node.
  find_package(rostest REQUIRED)
  foreach(t nominal transient repair replan cancel_resume operator no_planner planner_restart
            late_servers)
    add_rostest(test/${t}.test DEPENDENCIES executive_node)
  endforeach()
endif()
