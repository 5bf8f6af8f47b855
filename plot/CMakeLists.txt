# Figures of regions and polytopes, drawn with cairo (PNG and SVG).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(actpoly_plot src/region_plot.cc)
add_library(actpoly::plot ALIAS actpoly_plot)
target_include_directories(actpoly_plot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(actpoly_plot PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CAIRO)
actpoly_target_warnings(actpoly_plot)
