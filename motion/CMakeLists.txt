# Stances and motions checked by the lifted LP: one stance, and trajectories sample
# by sample (leg dynamics), their support phases' regions, and legs' force maps.
actpoly_add_module(actpoly_motion motion
  src/force_map.cc
  src/limit_names.cc
  src/stance_check.cc
  src/support_phases.cc
  src/trajectory.cc
)
target_link_libraries(actpoly_motion PUBLIC actpoly::wrench actpoly::legs PRIVATE actpoly::backends)
