# Motions: trajectories checked sample by sample (leg dynamics, the lifted LP).
actpoly_add_module(actpoly_motion motion
  src/binding_limit.cc
  src/trajectory.cc
)
target_link_libraries(actpoly_motion PUBLIC actpoly::wrench actpoly::legs PRIVATE actpoly::backends)
