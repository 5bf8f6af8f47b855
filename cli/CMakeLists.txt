# The `actpoly` command.
find_package(CLI11 CONFIG REQUIRED)
add_executable(actpoly main.cc analyze.cc demo.cc output_files.cc)
target_link_libraries(actpoly PRIVATE actpoly::scenario actpoly::wrench actpoly::backends actpoly::plot CLI11::CLI11)
actpoly_target_warnings(actpoly)
install(TARGETS actpoly RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
