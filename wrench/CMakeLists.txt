# Force polytopes, friction cones, wrench polytopes and feasibility queries.
add_library(actpoly_wrench
  src/actuation_polytope.cc
  src/feasibility.cc
  src/feasible_region.cc
  src/friction_cone.cc
  src/minkowski_sum.cc
  src/robot_stance.cc
  src/stance.cc
  src/wrench_polytopes.cc
)
add_library(actpoly::wrench ALIAS actpoly_wrench)
target_include_directories(actpoly_wrench PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(actpoly_wrench PUBLIC actpoly::backend_interface actpoly::legs)
actpoly_target_warnings(actpoly_wrench)
