actpoly_add_test(wrench_test
  SOURCES actuation_polytope_test.cc feasibility_test.cc feasible_region_test.cc friction_cone_test.cc
    near_symmetric_stance_test.cc robot_stance_test.cc stance_optimiser_test.cc stance_test.cc
    wrench_polytopes_test.cc
  LIBS actpoly::wrench actpoly::backends actpoly_wrench_cases actpoly_test_checks)
target_compile_definitions(wrench_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")

actpoly_add_test(wrench_property_test
  SOURCES actuation_polytope_property_test.cc wrench_polytopes_property_test.cc
  LIBS actpoly::wrench actpoly::backends actpoly_wrench_cases actpoly_test_checks rapidcheck rapidcheck_gtest)

# The structured sum's internal parts (wrench/src/minkowski), each on small
# summands whose sums are known by hand.
actpoly_add_test(minkowski_test
  SOURCES minkowski/exact_rows_test.cc minkowski/exact_summand_test.cc minkowski/exact_walk_test.cc
    minkowski/facet_enumeration_test.cc minkowski/facet_walk_test.cc minkowski/hash_table_test.cc
    minkowski/filtered_normal_test.cc minkowski/known_normals_test.cc
    minkowski/ridge_enumerator_test.cc
    minkowski/ridge_table_test.cc minkowski/rotation_test.cc minkowski/section_walk_test.cc
    minkowski/summand_faces_test.cc
  LIBS actpoly::wrench actpoly::backends actpoly_wrench_cases actpoly_test_checks)
target_include_directories(minkowski_test PRIVATE ${PROJECT_SOURCE_DIR}/wrench/src)
