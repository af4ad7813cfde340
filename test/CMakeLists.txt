cmake_minimum_required(VERSION 3.0.2)
project(asm_test)
find_package(catkin REQUIRED COMPONENTS rostest)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/run_assembly scripts/campaign scripts/send_faults
                      scripts/plot_run
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  file(GLOB ASM_TEST_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.test)
  foreach(t ${ASM_TEST_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
