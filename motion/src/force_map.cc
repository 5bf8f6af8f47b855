#include "actpoly/motion/force_map.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace actpoly {

ForceMap LegForceMap(const Robot& robot, const std::string& leg, const std::vector<FootContact>& feet, const Wrench& w,
                     const FrictionCone& friction, const ForceMapGrid& grid, const StanceCheckOptions& options,
                     const ConversionBackend& dd) {
  std::size_t moved = 0;
  while (moved < feet.size() && feet[moved].leg != leg) ++moved;
  if (moved == feet.size()) throw std::invalid_argument("force map: leg '" + leg + "' is not in the stance");
  if (grid.cells < 2 || grid.cells > 1001) {
    throw std::invalid_argument("force map: cells = " + std::to_string(grid.cells) + " must be in [2, 1001]");
  }
  if (!(grid.half_width > 0.0) || !std::isfinite(grid.half_width) || !grid.centre.allFinite()) {
    throw std::invalid_argument("force map: the grid's half-width must be finite and > 0, its centre finite");
  }
  const int n = grid.cells;
  ForceMap map;
  map.x = Eigen::VectorXd::LinSpaced(n, grid.centre.x() - grid.half_width, grid.centre.x() + grid.half_width);
  map.z = Eigen::VectorXd::LinSpaced(n, grid.centre.z() - grid.half_width, grid.centre.z() + grid.half_width);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  map.max_normal_force.setConstant(n, n, nan);
  map.margin.setConstant(n, n, nan);
  StanceCheckOptions with_forces = options;
  with_forces.max_normal_force = true;
  std::vector<FootContact> stance = feet;
  FootContact& foot = stance[moved];
  foot.q.reset();  // placed by IK at each cell
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      foot.p_WF = Eigen::Vector3d(map.x[c], grid.centre.y(), map.z[r]);
      const SampleVerdict verdict =
          CheckStance(robot, stance, w, friction, Eigen::Matrix3d::Identity(), with_forces, dd);
      if (verdict.q.size() != stance.size()) continue;  // a foot out of reach
      map.max_normal_force(r, c) = verdict.max_normal_force[moved];
      map.margin(r, c) = verdict.margin;
    }
  }
  return map;
}

}  // namespace actpoly
