find_package(benchmark REQUIRED)

# One benchmark binary for every suite: build/bench/actpoly_bench.
add_executable(actpoly_bench
  bench_robots.cc
  backends/conversion_benchmark.cc
  batch/batch_benchmark.cc
  legs/leg_benchmark.cc
  motion/trajectory_benchmark.cc
  wrench/wrench_benchmark.cc
)
target_link_libraries(actpoly_bench PRIVATE actpoly::backends actpoly::batch actpoly::scenario actpoly::motion actpoly::wrench actpoly_test_cases actpoly_wrench_cases
  benchmark::benchmark)
target_include_directories(actpoly_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(actpoly_bench PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  ACTPOLY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
actpoly_target_warnings(actpoly_bench)
