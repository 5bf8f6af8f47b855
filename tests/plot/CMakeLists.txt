pkg_check_modules(CAIRO_FOR_TESTS REQUIRED IMPORTED_TARGET cairo)
actpoly_add_test(plot_test
  SOURCES force_polytope_plot_test.cc heat_map_test.cc margin_plot_test.cc region_plot_test.cc
  LIBS actpoly::plot PkgConfig::CAIRO_FOR_TESTS)

# The main job: the HyQ demo runs, agrees with its independent routes
# (exit code 0) and writes its figure, a fresh PNG.
actpoly_cli_test(CliDemo.RunsAndWritesTheFigure
  ARGS demo -o ${CMAKE_CURRENT_BINARY_DIR}/cli_demo.png
  EXIT 0
  FILES ${CMAKE_CURRENT_BINARY_DIR}/cli_demo.png)
actpoly_cli_test(CliDemo.UnknownBackendIsBadInput
  ARGS demo --backend nonesuch -o ${CMAKE_CURRENT_BINARY_DIR}/unused.png
  EXIT 2
  STDERR "nonesuch"
  NO_FILE ${CMAKE_CURRENT_BINARY_DIR}/unused.png)
