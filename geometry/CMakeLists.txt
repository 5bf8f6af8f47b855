actpoly_add_module(actpoly_geometry geometry
  src/affine_hull.cc
  src/containment_index.cc
  src/convex_polygon.cc
  src/convex_set.cc
  src/demand.cc
  src/dual_simplex.cc
  src/h_polytope.cc
  src/interior.cc
  src/linear_program.cc
  src/operations.cc
  src/span_counter.cc
  src/v_polytope.cc
  src/validation.cc
)
target_link_libraries(actpoly_geometry PUBLIC Eigen3::Eigen)
