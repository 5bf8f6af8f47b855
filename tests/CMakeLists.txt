find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# actpoly_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, each
# test case registered with ctest.
function(actpoly_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} actpoly_test_cases GTest::gtest GTest::gtest_main)
  actpoly_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(geometry)
add_subdirectory(backends)
add_subdirectory(legs)
add_subdirectory(wrench)
add_subdirectory(motion)
add_subdirectory(batch)
add_subdirectory(plot)
add_subdirectory(scenario)
