# Polytopes with known combinatorics, shared by tests, benchmarks and the demo.
add_library(actpoly_test_cases STATIC cases.cc compare.cc)
target_include_directories(actpoly_test_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(actpoly_test_cases PUBLIC actpoly::geometry)
actpoly_target_warnings(actpoly_test_cases)

if(ACTPOLY_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # The correctness checks of docs/design.md §5 as GoogleTest assertions.
  add_library(actpoly_test_checks STATIC checks.cc)
  target_link_libraries(actpoly_test_checks PUBLIC actpoly_test_cases actpoly::backend_interface GTest::gtest)
  actpoly_target_warnings(actpoly_test_checks)
endif()

# Stances shared by the wrench tests and benchmarks, and GLPK as the
# reference LP solver.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(actpoly_wrench_cases STATIC wrench_cases.cc glpk_lp.cc)
target_include_directories(actpoly_wrench_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(actpoly_wrench_cases SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(actpoly_wrench_cases PUBLIC actpoly::wrench PRIVATE ${GLPK_LIBRARY})
actpoly_target_warnings(actpoly_wrench_cases)
