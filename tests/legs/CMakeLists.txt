find_package(orocos_kdl REQUIRED)  # the dynamics test compares with KDL's own solvers
actpoly_add_test(legs_test
  SOURCES hyq_test.cc callback_leg_test.cc leg_dynamics_test.cc robot_test.cc torque_speed_test.cc urdf_leg_test.cc
  LIBS actpoly::legs actpoly_wrench_cases ${orocos_kdl_LIBRARIES} rapidcheck rapidcheck_gtest
  THREADED UrdfLegTest.ComputeIsReentrantAcrossThreads)
# The dynamics test compares with KDL's own solvers on the leg's chain.
target_include_directories(legs_test PRIVATE ${PROJECT_SOURCE_DIR}/legs/src)
target_include_directories(legs_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(legs_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
