# The `actpoly` command.
find_package(CLI11 CONFIG REQUIRED)
# The target is actpoly_cli (actpoly::actpoly is the umbrella library); the
# executable is `actpoly`.
add_executable(actpoly_cli main.cc analyze.cc demo.cc force_map.cc output_files.cc progress.cc sample.cc trajectory.cc view.cc)
set_target_properties(actpoly_cli PROPERTIES OUTPUT_NAME actpoly)
target_link_libraries(actpoly_cli PRIVATE actpoly::actpoly CLI11::CLI11)
actpoly_target_warnings(actpoly_cli)
install(TARGETS actpoly_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
