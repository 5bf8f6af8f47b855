actpoly_add_test(motion_test
  SOURCES force_map_test.cc limit_names_test.cc stance_check_test.cc support_phases_test.cc trajectory_test.cc
  LIBS actpoly::motion actpoly::scenario actpoly::backends actpoly_wrench_cases)
target_compile_definitions(motion_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  ACTPOLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

actpoly_add_test(motion_property_test
  SOURCES trajectory_property_test.cc
  LIBS actpoly::motion actpoly::backends actpoly_wrench_cases rapidcheck rapidcheck_gtest)
