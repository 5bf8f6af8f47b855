# Stances and motions checked by the lifted LP: one stance, and trajectories sample
# by sample (leg dynamics), and their support phases' regions.
actpoly_add_module(actpoly_motion motion
  src/limit_names.cc
  src/stance_check.cc
  src/support_phases.cc
  src/trajectory.cc
)
target_link_libraries(actpoly_motion PUBLIC actpoly::wrench actpoly::legs PRIVATE actpoly::backends)
