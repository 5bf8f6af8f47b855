# Force polytopes, friction cones, wrench polytopes and feasibility queries.
actpoly_add_module(actpoly_wrench wrench
  src/actuation_polytope.cc
  src/binding_limits.cc
  src/feasible_region.cc
  src/friction_cone.cc
  src/lifted_lp.cc
  src/margin.cc
  src/minkowski/exact_rows.cc
  src/minkowski/exact_summand.cc
  src/minkowski/exact_walk.cc
  src/minkowski/facet_enumeration.cc
  src/minkowski/facet_ridges.cc
  src/minkowski/facet_vertices.cc
  src/minkowski/facet_walk.cc
  src/minkowski/filtered_normal.cc
  src/minkowski/known_normals.cc
  src/minkowski/ridge_enumerator.cc
  src/minkowski/ridge_table.cc
  src/minkowski/rotation.cc
  src/minkowski/section_walk.cc
  src/minkowski/summand_faces.cc
  src/minkowski/zonotope.cc
  src/minkowski_sum.cc
  src/required_wrench.cc
  src/robot_stance.cc
  src/stance.cc
  src/stance_optimiser.cc
  src/sum_workspace.cc
  src/wrench_polytopes.cc
)
target_link_libraries(actpoly_wrench PUBLIC actpoly::backend_interface actpoly::legs PRIVATE NLopt::nlopt)
