#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace actpoly {

/** One polygon of a region figure (vertices in m, counter-clockwise). */
struct PlotPolygon {
  std::string label;
  Eigen::Matrix2Xd vertices;
  std::array<double, 3> rgb = {0.2, 0.4, 0.8};
};

/** The colour of a region kind in every figure: "support" blue,
 * "actuation" grey, "feasible" green; any other kind PlotPolygon's default. */
std::array<double, 3> RegionColour(std::string_view kind);

/** A top view (x forward, y left, m) of CoM regions with the feet and the
 * CoM, or a motion's CoM path over the regions of its support phases. */
struct RegionPlot {
  std::string title;
  std::vector<PlotPolygon> regions;  ///< drawn in order, filled translucent, edged; in the legend when labelled
  Eigen::Matrix2Xd feet;             ///< foot positions
  std::vector<std::string> foot_names;
  std::optional<Eigen::Vector2d> com;
  std::string com_label;  ///< e.g. "CoM, margin 12.3 N"
  /** A CoM path (m), each step drawn green into a feasible sample, red into
   * an infeasible one (com_feasible: one per point). */
  Eigen::Matrix2Xd com_path;
  std::vector<bool> com_feasible;
  int width = 960;        ///< pixels (PNG) or points (SVG)
  int height = 720;
};

/**
 * Draws `plot` to `path`, PNG or SVG by its extension, with axes in metres,
 * a grid and a legend.
 * @throws std::invalid_argument for another extension, a figure with
 * nothing to draw, a CoM path without a feasibility per point, or a file
 * that cannot be written.
 */
void DrawRegionPlot(const RegionPlot& plot, const std::string& path);

}  // namespace actpoly
