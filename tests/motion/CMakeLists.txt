actpoly_add_test(motion_test
  SOURCES trajectory_test.cc
  LIBS actpoly::motion actpoly::backends actpoly_wrench_cases)
target_compile_definitions(motion_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
