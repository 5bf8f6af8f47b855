#include "binding_limit.h"

#include <cmath>

#include "actpoly/geometry/tolerances.h"
#include "actpoly/legs/urdf_leg.h"

namespace actpoly::internal {

std::string NameLimit(const LegModel& leg, const ContactSets& c, const Eigen::Matrix<double, 3, Eigen::Dynamic>& J,
                      int row) {
  const Eigen::Vector3d a = c.limits.A().row(row).transpose();
  const auto* urdf = dynamic_cast<const UrdfLeg*>(&leg);
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const double length = J.col(j).norm();
    if (!(length > 0.0)) continue;
    const Eigen::Vector3d u = J.col(j) / length;
    // τ_j = h_j − J_jᵀ f: the row −J_jᵀ f ≤ τ_max − h bounds it above.
    const bool at_max = (a + u).norm() <= kUnitNormalTolerance, at_min = (a - u).norm() <= kUnitNormalTolerance;
    if (!at_max && !at_min) continue;
    std::string joint = urdf ? urdf->joint_names()[j] : std::string("joint ");
    if (!urdf) joint += std::to_string(j);
    return c.name + " " + joint + " torque at its " + (at_max ? "maximum" : "minimum");
  }
  const HPolytope& C = c.cone;
  for (int k = 0; k < C.num_inequalities(); ++k) {
    if ((C.A().row(k).transpose() - a).norm() > kUnitNormalTolerance) continue;
    if (k < c.friction.edges) return c.name + " friction face " + std::to_string(k);
    return c.name + " normal force at its " + (a.dot(c.friction.normal) < 0.0 ? "minimum" : "maximum");
  }
  return c.name + " force limit (row " + std::to_string(row) + ")";
}

}  // namespace actpoly::internal
