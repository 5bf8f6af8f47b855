actpoly_add_test(geometry_test
  SOURCES
    affine_hull_test.cc
    containment_index_test.cc
    convex_polygon_test.cc
    dual_simplex_test.cc
    h_polytope_test.cc
    interior_test.cc
    linear_program_test.cc
    operations_test.cc
    span_counter_test.cc
    v_polytope_test.cc
  LIBS actpoly::geometry actpoly_test_cases)
