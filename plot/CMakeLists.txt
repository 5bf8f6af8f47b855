# Figures of regions, polytopes, margins and heat maps, drawn with cairo (PNG and SVG), and 3-D
# scenes for the browser (three.js, inlined).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
actpoly_add_module(actpoly_plot plot
  src/force_polytope_plot.cc
  src/heat_map.cc
  src/margin_plot.cc
  src/region_plot.cc
  src/scene_view.cc)
target_link_libraries(actpoly_plot PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CAIRO)
