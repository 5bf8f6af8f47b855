#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace actpoly {

/** Values on a grid of cells as colours, with the boundary of where they are
 * defined outlined (a leg's force map: its reachable set). */
struct HeatMap {
  std::string title;
  std::string x_label = "x [m]", y_label = "z [m]";
  std::string value_label;  ///< the colour bar's, e.g. "largest normal force [N]"
  Eigen::VectorXd x, y;     ///< cell centres, increasing, evenly spaced (m)
  /** rows: y, columns: x. NaN: no value (drawn grey; the line between such
   * cells and the others is drawn black); −∞ below the colour scale. */
  Eigen::MatrixXd values;
  std::optional<Eigen::Vector2d> marker;  ///< e.g. the nominal foot
  std::string marker_label;
  int width = 900, height = 760;
};

/**
 * Draws `map` to `path`, PNG or SVG by its extension: the cells coloured from
 * dark blue (the least finite value) through green to yellow (the largest),
 * a colour bar, axes in metres at equal scale.
 * @throws std::invalid_argument for another extension, fewer than 2 cells a
 * side, values not sized y × x, no finite value, or a file that cannot be
 * written.
 */
void DrawHeatMap(const HeatMap& map, const std::string& path);

}  // namespace actpoly
