# Scenario files (JSON, docs/scenario.md) and the analysis `actpoly analyze` runs.
find_package(nlohmann_json 3 REQUIRED)
actpoly_add_module(actpoly_scenario scenario
  src/analysis.cc
  src/contacts.cc
  src/reader_parts.cc
  src/scenario_reader.cc
  src/scenario_writer.cc
  src/trajectory_reader.cc
  src/trajectory_writer.cc
)
target_link_libraries(actpoly_scenario PUBLIC actpoly::motion actpoly::wrench actpoly::legs PRIVATE actpoly::backends
  nlohmann_json::nlohmann_json)
