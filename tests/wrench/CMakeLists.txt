actpoly_add_test(wrench_test
  SOURCES actuation_polytope_test.cc feasibility_test.cc feasible_region_test.cc friction_cone_test.cc
    near_symmetric_stance_test.cc robot_stance_test.cc stance_optimiser_test.cc stance_test.cc
    wrench_polytopes_test.cc
  LIBS actpoly::wrench actpoly::backends actpoly_wrench_cases actpoly_test_checks)
target_compile_definitions(wrench_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")

actpoly_add_test(wrench_property_test
  SOURCES actuation_polytope_property_test.cc wrench_polytopes_property_test.cc
  LIBS actpoly::wrench actpoly::backends actpoly_wrench_cases actpoly_test_checks rapidcheck rapidcheck_gtest)
