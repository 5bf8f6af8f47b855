#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace actpoly {

/** One leg's force polytope (N, in the frame of its Jacobian) with its
 * friction cone: drawn as a 3-D view and its projections on the xz and yz
 * planes, side by side. */
struct ForcePolytopePlot {
  std::string title;
  Eigen::Matrix3Xd vertices;                ///< the polytope's vertices
  std::vector<std::vector<int>> facets;     ///< each facet's vertex columns (a Conversion's incidence)
  Eigen::Matrix3Xd cone_edges;              ///< the friction cone's edge rays (unit columns), or none
  int width = 1200;                         ///< pixels (PNG) or points (SVG)
  int height = 440;
};

/**
 * Draws `plot` to `path` (PNG or SVG by its extension): each facet a
 * translucent polygon, the cone's edges from the origin to the polytope's
 * extent, axes in N on the projections.
 * @throws std::invalid_argument for another extension, no vertices, a
 * facet index out of range, or a file that cannot be written.
 */
void DrawForcePolytopePlot(const ForcePolytopePlot& plot, const std::string& path);

}  // namespace actpoly
