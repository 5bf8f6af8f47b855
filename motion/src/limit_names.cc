#include "actpoly/motion/limit_names.h"

#include "actpoly/geometry/tolerances.h"
#include "actpoly/legs/urdf_leg.h"

namespace actpoly {

std::vector<std::string> JointNames(const LegModel& leg) {
  const auto* urdf = dynamic_cast<const UrdfLeg*>(&leg);
  return urdf ? urdf->joint_names() : std::vector<std::string>{};
}

Limit IdentifyLimit(const std::string& contact, const FrictionCone& friction,
                    const Eigen::Matrix<double, 3, Eigen::Dynamic>& J, const Eigen::Vector3d& a,
                    const std::vector<std::string>& joint_names) {
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const double length = J.col(j).norm();
    if (!(length > 0.0)) continue;
    const Eigen::Vector3d u = J.col(j) / length;
    // τ_j = h_j − J_jᵀ f: the row −J_jᵀ f ≤ τ_max − h bounds it above.
    const bool at_max = (a + u).norm() <= kUnitNormalTolerance, at_min = (a - u).norm() <= kUnitNormalTolerance;
    if (!at_max && !at_min) continue;
    const std::string joint = static_cast<std::size_t>(j) < joint_names.size()
                                  ? joint_names[static_cast<std::size_t>(j)]
                                  : "joint " + std::to_string(j);
    return {Limit::Kind::kJointTorque, static_cast<int>(j), at_max,
            contact + " " + joint + " torque at its " + (at_max ? "maximum" : "minimum")};
  }
  const HPolytope C = friction.ToHPolytope();
  for (int k = 0; k < C.num_inequalities(); ++k) {
    if ((C.A().row(k).transpose() - a).norm() > kUnitNormalTolerance) continue;
    if (k < friction.edges) {
      return {Limit::Kind::kFrictionFace, k, false, contact + " friction face " + std::to_string(k)};
    }
    const bool upper = a.dot(friction.normal) > 0.0;
    return {Limit::Kind::kNormalForce, 0, upper, contact + " normal force at its " + (upper ? "maximum" : "minimum")};
  }
  return {Limit::Kind::kOther, 0, false, contact + " force limit"};
}

}  // namespace actpoly
