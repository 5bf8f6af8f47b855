find_package(benchmark REQUIRED)

# One benchmark binary for every suite: build/bench/actpoly_bench.
add_executable(actpoly_bench
  backends/conversion_benchmark.cc
)
target_link_libraries(actpoly_bench PRIVATE actpoly::backends actpoly_test_cases benchmark::benchmark)
actpoly_target_warnings(actpoly_bench)
