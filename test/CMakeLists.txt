cmake_minimum_required(VERSION 3.0.2)
project(asm_test)
find_package(catkin REQUIRED COMPONENTS rostest)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/run_assembly scripts/campaign scripts/send_faults
                      scripts/plot_run
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The end-to-end runs that complete today. The others (test/*.test too) do not yet: the
  # skid-steer drives of two_squares / four_square_lattice and the runs with a wheel stall, a
  # drop in transit or a misaligned placement, and the executive restart (whose outcome depends
  # on when the kill lands), end at an operator request on a drive the
  # simulator's base cannot follow (see README.md, "Status"). They run by hand:
  #   rostest asm_test nominal_four_square.test
  set(ASM_TEST_PASSING nominal_single_square fault_brace_failure fault_grasp_failure
      fault_markers_occluded fault_permanent_obstacle fault_transient_obstacle fault_estop
      restart_planner)
  foreach(t ${ASM_TEST_PASSING})
    add_rostest(test/${t}.test)
  endforeach()
endif()
