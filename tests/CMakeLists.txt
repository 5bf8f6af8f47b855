find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# actpoly_add_test(NAME SOURCES... LIBS ... [THREADED filter]): one
# GoogleTest binary, each test case registered with ctest. THREADED names, as
# a --gtest_filter, the cases that run code on more than one thread. Under
# ACTPOLY_SANITIZE_THREAD only those cases are registered, with the label
# `threads`, and a binary without any is not built by default.
# Property tests (rapidcheck) draw their cases from ACTPOLY_RC_PARAMS, set
# on every test: a plain `ctest` runs the same cases every time, and a
# failure prints the seed and the minimised case.
set(ACTPOLY_RC_PARAMS "seed=20261214 max_success=300" CACHE STRING
    "rapidcheck's parameters for the property tests (RC_PARAMS)")
function(actpoly_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "THREADED" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} actpoly_test_cases GTest::gtest GTest::gtest_main)
  actpoly_target_warnings(${name})
  if(NOT ACTPOLY_SANITIZE_THREAD)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RC_PARAMS=${ACTPOLY_RC_PARAMS}")
  elseif(arg_THREADED)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER ${arg_THREADED}
                         PROPERTIES LABELS threads ENVIRONMENT "RC_PARAMS=${ACTPOLY_RC_PARAMS}")
  else()
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endfunction()

# actpoly_cli_test(NAME ARGS args... EXIT code [STDOUT regex] [STDERR regex]
#                  [FILES files...] [NO_FILE file]): `actpoly args...` run by
# tests/scenario/run_command.cmake, which checks the exit code and every
# expectation given (and so must not be paired with PASS_REGULAR_EXPRESSION).
function(actpoly_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT;STDOUT;STDERR;NO_FILE" "ARGS;FILES")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;${arg_ARGS}" -DEXPECT_EXIT=${arg_EXIT}
            "-DEXPECT_STDOUT=${arg_STDOUT}" "-DEXPECT_STDERR=${arg_STDERR}" "-DEXPECT_FILES=${arg_FILES}"
            "-DEXPECT_NO_FILE=${arg_NO_FILE}" -P ${PROJECT_SOURCE_DIR}/tests/scenario/run_command.cmake)
endfunction()

add_subdirectory(geometry)
add_subdirectory(backends)
add_subdirectory(legs)
add_subdirectory(wrench)
add_subdirectory(motion)
add_subdirectory(batch)
add_subdirectory(plot)
add_subdirectory(scenario)
