pkg_check_modules(CAIRO_FOR_TESTS REQUIRED IMPORTED_TARGET cairo)
actpoly_add_test(plot_test
  SOURCES force_polytope_plot_test.cc heat_map_test.cc margin_plot_test.cc region_plot_test.cc
  LIBS actpoly::plot PkgConfig::CAIRO_FOR_TESTS)

# The main job: the HyQ demo runs, agrees with its independent routes
# (exit code 0) and writes its figure, a fresh PNG.
set(run_command ${PROJECT_SOURCE_DIR}/tests/scenario/run_command.cmake)
add_test(NAME CliDemo.RunsAndWritesTheFigure
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;demo;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_demo.png"
          -DEXPECT_EXIT=0 "-DEXPECT_FILES=${CMAKE_CURRENT_BINARY_DIR}/cli_demo.png" -P ${run_command})
add_test(NAME CliDemo.UnknownBackendIsBadInput
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:actpoly_cli>;demo;--backend;nonesuch;-o;${CMAKE_CURRENT_BINARY_DIR}/unused.png"
          -DEXPECT_EXIT=2 "-DEXPECT_STDERR=nonesuch" -DEXPECT_NO_FILE=${CMAKE_CURRENT_BINARY_DIR}/unused.png -P ${run_command})
