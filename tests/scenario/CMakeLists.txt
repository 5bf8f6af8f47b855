find_package(nlohmann_json 3 REQUIRED)
actpoly_add_test(scenario_test
  SOURCES scenario_test.cc
  LIBS actpoly::scenario actpoly::backends actpoly_wrench_cases nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_test PRIVATE
  ACTPOLY_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios"
  ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  ACTPOLY_SCENARIO_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command: analyze writes both files; check prints the table; bad input
# is exit code 2 with the JSON path named, and no result file.
set(scenarios ${PROJECT_SOURCE_DIR}/examples/scenarios)
set(out ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME Cli.AnalyzeWritesTheResultAndTheFigure
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly>;analyze;${scenarios}/hyq_stance.json;-o;${out}/hyq_result.json;--plot;${out}/hyq_regions.svg;--plot-forces;${out}/hyq_forces_"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/hyq_result.json;${out}/hyq_regions.svg;${out}/hyq_forces_LF.png;${out}/hyq_forces_RH.png"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.AnalyzeReadsAUrdfRobot
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly>;analyze;${scenarios}/solo12_urdf.json;-o;${out}/solo_result.json"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/solo_result.json" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.CheckPrintsTheQueryTable COMMAND actpoly check ${scenarios}/jacobians.json --quiet)
set_tests_properties(Cli.CheckPrintsTheQueryTable PROPERTIES PASS_REGULAR_EXPRESSION "CoM \\[m\\] +FWP +LP")
add_test(NAME Cli.CheckRunsTheStanceOptimiser COMMAND actpoly check ${scenarios}/hyq_optimise.json --quiet)
set_tests_properties(Cli.CheckRunsTheStanceOptimiser PROPERTIES
  PASS_REGULAR_EXPRESSION "best CoM \\([-0-9. ]+\\) m: margin [-0-9.]+ N \\(from [-0-9.]+ N at the start\\), [0-9]+ evaluations")
add_test(NAME Cli.BadScenarioIsExitCodeTwoAndWritesNothing
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly>;analyze;${CMAKE_CURRENT_SOURCE_DIR}/data/bad_mu.json;-o;${out}/bad_result.json"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=bad_mu.json: contacts\\[0\\].mu: must be > 0, got -0.5"
          -DEXPECT_NO_FILE=${out}/bad_result.json -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.MissingScenarioFileIsExitCodeTwo
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly>;check;${out}/no_such_scenario.json"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=cannot be read" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
