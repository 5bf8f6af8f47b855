actpoly_add_test(legs_test
  SOURCES hyq_test.cc callback_leg_test.cc robot_test.cc urdf_leg_test.cc
  LIBS actpoly::legs actpoly_wrench_cases)
target_compile_definitions(legs_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
