actpoly_add_test(legs_test
  SOURCES hyq_test.cc callback_leg_test.cc robot_test.cc
  LIBS actpoly::legs actpoly_wrench_cases)
