# Scenario, trajectory and sampling-spec files (JSON, docs/scenario.md), the
# analysis `actpoly analyze` runs, and labelled stance datasets (HDF5).
find_package(nlohmann_json 3 REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
actpoly_add_module(actpoly_scenario scenario
  src/analysis.cc
  src/contacts.cc
  src/force_mesh.cc
  src/reader_parts.cc
  src/sample_spec.cc
  src/scenario_reader.cc
  src/scenario_writer.cc
  src/stance_dataset.cc
  src/stance_view.cc
  src/trajectory_reader.cc
  src/trajectory_view.cc
  src/trajectory_writer.cc
)
target_link_libraries(actpoly_scenario PUBLIC actpoly::batch actpoly::motion actpoly::plot actpoly::wrench actpoly::legs PRIVATE actpoly::backends
  nlohmann_json::nlohmann_json PkgConfig::HDF5)
