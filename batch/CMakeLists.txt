# Many stances and motions at once, on every core (oneTBB), and sampled
# stance distributions.
find_package(TBB REQUIRED)
actpoly_add_module(actpoly_batch batch
  src/stance_batch.cc
  src/stance_sampler.cc
)
target_link_libraries(actpoly_batch PUBLIC actpoly::motion PRIVATE actpoly::backends TBB::tbb)
