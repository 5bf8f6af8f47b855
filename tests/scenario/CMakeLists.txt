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
actpoly_cli_test(Cli.AnalyzeWritesTheResultAndTheFigure
  ARGS analyze ${scenarios}/hyq_stance.json -o ${out}/hyq_result.json --plot ${out}/hyq_regions.svg --plot-forces ${out}/hyq_forces_
  EXIT 0
  FILES ${out}/hyq_result.json ${out}/hyq_regions.svg ${out}/hyq_forces_LF.png ${out}/hyq_forces_RH.png)
actpoly_cli_test(Cli.AnalyzeReadsAUrdfRobot
  ARGS analyze ${scenarios}/solo12_urdf.json -o ${out}/solo_result.json
  EXIT 0
  FILES ${out}/solo_result.json)
actpoly_cli_test(Cli.CheckPrintsTheQueryTable
  ARGS check ${scenarios}/jacobians.json --quiet
  EXIT 0
  STDOUT "CoM \\[m\\] +FWP +LP")
actpoly_cli_test(Cli.OptimiserOnTwoFeetSaysInfeasibleEverywhere
  ARGS check ${CMAKE_CURRENT_SOURCE_DIR}/data/two_feet_optimise.json --quiet
  EXIT 0
  STDOUT "infeasible everywhere searched: no CoM within the search box can stand")
actpoly_cli_test(Cli.CheckRunsTheStanceOptimiser
  ARGS check ${scenarios}/hyq_optimise.json --quiet
  EXIT 0
  STDOUT "best CoM \\([-0-9. ]+\\) m: margin [-0-9.]+ N \\(from [-0-9.]+ N at the start\\), [0-9]+ evaluations")
# Trajectories: the crawl pushed out of its support says when and why it
# fails, and writes its result and its figure.
set(trajectories ${PROJECT_SOURCE_DIR}/examples/trajectories)
actpoly_cli_test(Cli.TrajectorySaysWhenAndWhyTheCrawlFails
  ARGS trajectory ${trajectories}/hyq_crawl_pushed_out.json -o ${out}/crawl_result.json --plot ${out}/crawl_margin.png --top-view ${out}/crawl_top.svg --quiet
  EXIT 0
  FILES ${out}/crawl_result.json ${out}/crawl_margin.png ${out}/crawl_top.svg
  STDOUT "infeasible from t = 0.35 s: [LR][FH] [^\n]* beyond its limit")

# A hop with a flight phase passes (the CoM falls freely in the air); the
# same schedule hovering in the air fails at the first flight sample.
actpoly_cli_test(Cli.TrajectoryWithAFlightPhasePasses
  ARGS trajectory ${trajectories}/hyq_hop.json --quiet
  EXIT 0
  STDOUT "105 samples, t = 0 … 0.261162 s: feasible throughout\nleast margin [0-9.]+ N at t = [0-9.]+ s \\(24 of 105 samples without one: 24 in flight\\)")
actpoly_cli_test(Cli.TrajectoryThatHoversFails
  ARGS trajectory ${trajectories}/hyq_hover.json --quiet
  EXIT 0
  STDOUT "infeasible from t = 0.1 s: no foot is in contact \\(a flight phase\\), so the CoM must fall freely .* needs 833.9 N")

# `actpoly force-map`: HyQ's LF foot over a grid, both heat maps written and
# the reachable count reported.
actpoly_cli_test(Cli.ForceMapWritesBothHeatMaps
  ARGS force-map ${PROJECT_SOURCE_DIR}/examples/scenarios/hyq_stance.json --leg LF -o ${out}/lf_force.png --margin ${out}/lf_margin.svg --cells 21
  EXIT 0
  FILES ${out}/lf_force.png ${out}/lf_margin.svg
  STDOUT "LF: [0-9]+ of 441 foot positions reachable; the largest normal force, [0-9.]+ N, at x = ")
actpoly_cli_test(Cli.ForceMapOfALegNotInTheStanceIsBadInput
  ARGS force-map ${PROJECT_SOURCE_DIR}/examples/scenarios/hyq_stance.json --leg XX -o ${out}/xx_force.png
  EXIT 2
  NO_FILE ${out}/xx_force.png
  STDERR "--leg XX is not among the contacts")

# `actpoly sample`: the example spec's stances labelled on two threads, as HDF5.
set(datasets ${PROJECT_SOURCE_DIR}/examples/datasets)
actpoly_cli_test(Cli.SampleWritesALabelledDataset
  ARGS sample ${datasets}/hyq_stances.json -o ${out}/stances.h5 --count 500 --threads 2 --quiet
  EXIT 0
  FILES ${out}/stances.h5
  STDOUT "500 stances \\(0 … 499, seed 20261218\\): [0-9]+ feasible")
set_tests_properties(Cli.SampleWritesALabelledDataset PROPERTIES LABELS threads)
actpoly_cli_test(Cli.SampleIntoAMissingFolderLeavesNothing
  ARGS sample ${datasets}/hyq_stances.json -o ${out}/no/such/folder/stances.h5 --count 5 --quiet
  EXIT 2
  STDERR "could not write .*no directory")

# `actpoly view`: the HyQ stance as one HTML page; without three.js, a clear error and no page.
actpoly_cli_test(Cli.ViewWritesTheStancePage
  ARGS view ${scenarios}/hyq_stance.json -o ${out}/stance.html
  EXIT 0
  FILES ${out}/stance.html)
actpoly_cli_test(Cli.ViewWritesTheMotionPage
  ARGS view ${trajectories}/hyq_trot.json -o ${out}/trot.html
  EXIT 0
  FILES ${out}/trot.html
  STDOUT "201 frames\\) is in ")
actpoly_cli_test(Cli.ViewWithoutThreeJsLeavesNoPage
  ARGS view ${scenarios}/hyq_stance.json -o ${out}/no_three.html --three-js ${out}/no_such_folder
  EXIT 2
  STDERR "three.js is not at .*libjs-three"
  NO_FILE ${out}/no_three.html)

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
  actpoly_cli_test(Cli.Bad.${command}.${file}
    ARGS ${command} ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/${file} -o ${out}/bad_${file}
    EXIT 2
    STDERR "${file}: ${fragment}"
    NO_FILE ${out}/bad_${file})
endforeach()
# Outputs: a result file that would overwrite the scenario, a figure in a
# folder that does not exist, and a scenario that never ends are refused
# with exit code 2, leaving no file behind.
actpoly_cli_test(Cli.ResultFileThatIsTheScenarioIsRefused
  ARGS analyze ${scenarios}/jacobians.json -o ${scenarios}/jacobians.json --quiet
  EXIT 2
  STDERR "is the scenario file itself")
actpoly_cli_test(Cli.FigureInAMissingFolderLeavesNoResult
  ARGS analyze ${scenarios}/hyq_stance.json -o ${out}/no_folder_result.json --plot ${out}/no/such/folder/regions.png --quiet
  EXIT 2
  STDERR "--plot .*does not exist"
  NO_FILE ${out}/no_folder_result.json)
actpoly_cli_test(Cli.LegThatCannotNameAFileIsRefused
  ARGS analyze ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/leg_escape.json -o ${out}/escape_result.json --plot-forces ${out}/escape_ --quiet
  EXIT 2
  STDERR "leg '../escape' cannot name a file"
  NO_FILE ${out}/escape_result.json)
actpoly_cli_test(Cli.EndlessScenarioIsRefused
  ARGS check /dev/zero
  EXIT 2
  STDERR "is larger than 67108864 bytes")
actpoly_cli_test(Cli.MissingScenarioFileIsExitCodeTwo
  ARGS check ${out}/no_such_scenario.json
  EXIT 2
  STDERR "cannot be read")
