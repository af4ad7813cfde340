cmake_minimum_required(VERSION 3.0.2)
project(asm_test)
find_package(catkin REQUIRED COMPONENTS rostest)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/run_assembly scripts/campaign scripts/send_faults
                      scripts/plot_run
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Every end-to-end rostest, the 3-run seeded campaign on the single square included (the
  # four-square campaign's target is not met yet: README.md, "Status"; by hand).
  set(ASM_TEST_PASSING nominal_single_square nominal_two_squares nominal_four_square campaign
      fault_brace_failure fault_grasp_failure fault_markers_occluded fault_permanent_obstacle
      fault_transient_obstacle fault_wheel_stall fault_misaligned_placement fault_drop_in_transit
      fault_estop restart_planner restart_executive restart_executive_crash
      restart_executive_install lockstep_repeat demo_schedule)
  foreach(t ${ASM_TEST_PASSING})
    add_rostest(test/${t}.test)
  endforeach()
  # The run driver's own cleanup (no stack).
  add_rostest(test/runner_cleanup.test)
  # The campaign's reading of run records (no stack).
  add_rostest(test/records.test)
endif()
