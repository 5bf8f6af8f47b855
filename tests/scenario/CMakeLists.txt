find_package(nlohmann_json 3 REQUIRED)
actpoly_add_test(scenario_test
  SOURCES robot_section_test.cc scenario_test.cc
  LIBS actpoly::scenario actpoly::backends actpoly_wrench_cases nlohmann_json::nlohmann_json)
find_package(rapidcheck REQUIRED)
actpoly_add_test(scenario_property_test
  SOURCES scenario_property_test.cc
  LIBS actpoly::scenario rapidcheck rapidcheck_gtest)
target_compile_definitions(scenario_property_test PRIVATE ACTPOLY_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios")
target_compile_definitions(scenario_test PRIVATE
  ACTPOLY_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios"
  ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  ACTPOLY_SCENARIO_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The command: analyze writes both files; check prints the table; bad input
# is exit code 2 with the JSON path named, and no result file.
set(scenarios ${PROJECT_SOURCE_DIR}/examples/scenarios)
set(out ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME Cli.AnalyzeWritesTheResultAndTheFigure
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;analyze;${scenarios}/hyq_stance.json;-o;${out}/hyq_result.json;--plot;${out}/hyq_regions.svg;--plot-forces;${out}/hyq_forces_"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/hyq_result.json;${out}/hyq_regions.svg;${out}/hyq_forces_LF.png;${out}/hyq_forces_RH.png"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.AnalyzeReadsAUrdfRobot
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;analyze;${scenarios}/solo12_urdf.json;-o;${out}/solo_result.json"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/solo_result.json" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.CheckPrintsTheQueryTable
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;check;${scenarios}/jacobians.json;--quiet"
          -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=CoM \\[m\\] +FWP +LP" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.OptimiserOnTwoFeetSaysInfeasibleEverywhere
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;check;${CMAKE_CURRENT_SOURCE_DIR}/data/two_feet_optimise.json;--quiet"
          -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=infeasible everywhere searched: no CoM within the search box can stand"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.CheckRunsTheStanceOptimiser
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;check;${scenarios}/hyq_optimise.json;--quiet"
          -DEXPECT_EXIT=0
          "-DEXPECT_STDOUT=best CoM \\([-0-9. ]+\\) m: margin [-0-9.]+ N \\(from [-0-9.]+ N at the start\\), [0-9]+ evaluations"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
# Trajectories: the crawl pushed out of its support says when and why it
# fails, and writes its result and its figure.
set(trajectories ${PROJECT_SOURCE_DIR}/examples/trajectories)
add_test(NAME Cli.TrajectorySaysWhenAndWhyTheCrawlFails
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;trajectory;${trajectories}/hyq_crawl_pushed_out.json;-o;${out}/crawl_result.json;--plot;${out}/crawl_margin.png;--top-view;${out}/crawl_top.svg;--quiet"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/crawl_result.json;${out}/crawl_margin.png;${out}/crawl_top.svg" "-DEXPECT_STDOUT=infeasible from t = 0.35 s: [LR][FH] [^\n]* beyond its limit"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)

# A hop with a flight phase passes (the CoM falls freely in the air); the
# same schedule hovering in the air fails at the first flight sample.
add_test(NAME Cli.TrajectoryWithAFlightPhasePasses
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;trajectory;${trajectories}/hyq_hop.json;--quiet"
          -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=105 samples, t = 0 … 0.261162 s: feasible throughout\nleast margin [0-9.]+ N at t = [0-9.]+ s \\(24 of 105 samples without one: 24 in flight\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.TrajectoryThatHoversFails
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;trajectory;${trajectories}/hyq_hover.json;--quiet"
          -DEXPECT_EXIT=0
          "-DEXPECT_STDOUT=infeasible from t = 0.1 s: no foot is in contact \\(a flight phase\\), so the CoM must fall freely .* needs 833.9 N"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)

# `actpoly force-map`: HyQ's LF foot over a grid, both heat maps written and
# the reachable count reported.
add_test(NAME Cli.ForceMapWritesBothHeatMaps
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;force-map;${PROJECT_SOURCE_DIR}/examples/scenarios/hyq_stance.json;--leg;LF;-o;${out}/lf_force.png;--margin;${out}/lf_margin.svg;--cells;21"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/lf_force.png;${out}/lf_margin.svg" "-DEXPECT_STDOUT=LF: [0-9]+ of 441 foot positions reachable; the largest normal force, [0-9.]+ N, at x = "
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.ForceMapOfALegNotInTheStanceIsBadInput
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;force-map;${PROJECT_SOURCE_DIR}/examples/scenarios/hyq_stance.json;--leg;XX;-o;${out}/xx_force.png"
          -DEXPECT_EXIT=2 -DEXPECT_NO_FILE=${out}/xx_force.png "-DEXPECT_STDERR=--leg XX is not among the contacts"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)

# `actpoly sample`: the example spec's stances labelled on two threads, as HDF5.
set(datasets ${PROJECT_SOURCE_DIR}/examples/datasets)
add_test(NAME Cli.SampleWritesALabelledDataset
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;sample;${datasets}/hyq_stances.json;-o;${out}/stances.h5;--count;500;--threads;2;--quiet"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/stances.h5" "-DEXPECT_STDOUT=500 stances \\(0 … 499, seed 20261218\\): [0-9]+ feasible"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
set_tests_properties(Cli.SampleWritesALabelledDataset PROPERTIES LABELS threads)
add_test(NAME Cli.SampleIntoAMissingFolderLeavesNothing
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;sample;${datasets}/hyq_stances.json;-o;${out}/no/such/folder/stances.h5;--count;5;--quiet"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=could not write .*no directory" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)

# `actpoly view`: the HyQ stance as one HTML page; without three.js, a clear error and no page.
add_test(NAME Cli.ViewWritesTheStancePage
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;view;${scenarios}/hyq_stance.json;-o;${out}/stance.html"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/stance.html" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.ViewWritesTheMotionPage
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;view;${trajectories}/hyq_trot.json;-o;${out}/trot.html"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${out}/trot.html" "-DEXPECT_STDOUT=201 frames\\) is in "
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.ViewWithoutThreeJsLeavesNoPage
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;view;${scenarios}/hyq_stance.json;-o;${out}/no_three.html;--three-js;${out}/no_such_folder"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=three.js is not at .*libjs-three" -DEXPECT_NO_FILE=${out}/no_three.html
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)

# Bad inputs (data/bad/FILE): exit code 2, a message that names the file,
# the JSON path and the value (the fragment after the file), and no result
# file. Each entry: the command, the file, the fragment.
set(bad_inputs
  "analyze|mu_negative.json|contacts\\[0\\].mu: must be > 0, got -0.5"
  "analyze|mu_huge.json|contacts\\[2\\].mu: must be ≤ 1000000.0, got 1e\\+300"
  "analyze|cone_edges_wrapping.json|contacts\\[0\\].cone_edges: must be in \\[3, 16\\], got 4294967299"
  "analyze|cone_edges_negative.json|contacts\\[0\\].cone_edges: must be in \\[3, 16\\], got -2147483649"
  "analyze|cone_edges_too_many.json|contacts\\[1\\].cone_edges: must be in \\[3, 16\\], got 64"
  "analyze|nested_com_query.json|queries.com_positions\\[0\\]: must have 3 entries"
  "analyze|number_overflow.json|not valid JSON: .*number overflow parsing '1e400'"
  "analyze|nul_after_json.json|not a JSON text: a NUL byte at offset"
  "analyze|deep_nesting.json|not a scenario: nested deeper than 32 levels"
  "analyze|mass_overflowing.json|queries.com_positions\\[0\\]: the required wrench of mass 1e\\+308 kg here overflows"
  "analyze|torque_min_above_max.json|torque_limits.LF: min\\[0\\] = 10.0 exceeds max\\[0\\] = -10.0"
  "analyze|leg_empty.json|contacts\\[1\\].leg: must name the leg or the contact, got \"\""
  "trajectory|trajectory_time_backwards.json|samples\\[1\\].t: must be later than the sample before's, got 0.0"
  "trajectory|trajectory_unknown_leg.json|samples\\[0\\].feet.XX: robot 'hyq' has no leg 'XX'"
  "trajectory|trajectory_angles_without_foot.json|samples\\[0\\].joint_positions.RH: names no foot of this sample's `feet`"
  "trajectory|trajectory_angles_elsewhere.json|samples\\[0\\] \\(t = 0 s\\): feet.LF is 0.[0-9]+ m from where joint_positions.LF put the foot"
  "sample|sample_mu_inverted.json|mu: must be \\[min, max\\] with min <= max"
  "sample|sample_unknown_leg.json|feet.XX: robot 'hyq' has no leg 'XX'"
  "sample|sample_negative_box.json|foot_box: half-widths must be >= 0")
foreach(entry IN LISTS bad_inputs)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 command)
  list(GET parts 1 file)
  list(GET parts 2 fragment)
  add_test(NAME Cli.Bad.${command}.${file}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;${command};${CMAKE_CURRENT_SOURCE_DIR}/data/bad/${file};-o;${out}/bad_${file}"
            -DEXPECT_EXIT=2 "-DEXPECT_STDERR=${file}: ${fragment}"
            -DEXPECT_NO_FILE=${out}/bad_${file} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
endforeach()
# Outputs: a result file that would overwrite the scenario, a figure in a
# folder that does not exist, and a scenario that never ends are refused
# with exit code 2, leaving no file behind.
add_test(NAME Cli.ResultFileThatIsTheScenarioIsRefused
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;analyze;${scenarios}/jacobians.json;-o;${scenarios}/jacobians.json;--quiet"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=is the scenario file itself" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.FigureInAMissingFolderLeavesNoResult
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;analyze;${scenarios}/hyq_stance.json;-o;${out}/no_folder_result.json;--plot;${out}/no/such/folder/regions.png;--quiet"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=--plot .*does not exist" -DEXPECT_NO_FILE=${out}/no_folder_result.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.LegThatCannotNameAFileIsRefused
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;analyze;${CMAKE_CURRENT_SOURCE_DIR}/data/bad/leg_escape.json;-o;${out}/escape_result.json;--plot-forces;${out}/escape_;--quiet"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=leg '../escape' cannot name a file" -DEXPECT_NO_FILE=${out}/escape_result.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.EndlessScenarioIsRefused
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;check;/dev/zero"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=is larger than 67108864 bytes" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
add_test(NAME Cli.MissingScenarioFileIsExitCodeTwo
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;check;${out}/no_such_scenario.json"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=cannot be read" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_command.cmake)
