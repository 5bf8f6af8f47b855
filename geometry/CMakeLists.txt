add_library(actpoly_geometry
  src/affine_hull.cc
  src/convex_set.cc
  src/demand.cc
  src/h_polytope.cc
  src/interior.cc
  src/linear_program.cc
  src/operations.cc
  src/v_polytope.cc
  src/validation.cc
)
add_library(actpoly::geometry ALIAS actpoly_geometry)
target_include_directories(actpoly_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(actpoly_geometry PUBLIC Eigen3::Eigen)
actpoly_target_warnings(actpoly_geometry)
