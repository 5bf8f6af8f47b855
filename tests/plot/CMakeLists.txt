pkg_check_modules(CAIRO_FOR_TESTS REQUIRED IMPORTED_TARGET cairo)
actpoly_add_test(plot_test
  SOURCES force_polytope_plot_test.cc heat_map_test.cc margin_plot_test.cc region_plot_test.cc
  LIBS actpoly::plot PkgConfig::CAIRO_FOR_TESTS)

# The main job: the HyQ demo runs, agrees with its independent routes
# (exit code 0) and writes its figure.
add_test(NAME CliDemo.RunsAndWritesTheFigure
  COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:actpoly_cli> demo -o cli_demo.png)
add_test(NAME CliDemo.FigureIsAValidPng
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/cli_demo.png)
set_tests_properties(CliDemo.FigureIsAValidPng PROPERTIES DEPENDS CliDemo.RunsAndWritesTheFigure
  PASS_REGULAR_EXPRESSION "PNG")
add_test(NAME CliDemo.UnknownBackendIsBadInput COMMAND actpoly_cli demo --backend nonesuch -o unused.png)
set_tests_properties(CliDemo.UnknownBackendIsBadInput PROPERTIES WILL_FAIL TRUE)
