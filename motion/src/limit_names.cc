#include "actpoly/motion/limit_names.h"

#include <cmath>
#include <numbers>

#include "actpoly/geometry/tolerances.h"
#include "actpoly/legs/urdf_leg.h"

namespace actpoly {

std::vector<std::string> JointNames(const LegModel& leg) {
  const auto* urdf = dynamic_cast<const UrdfLeg*>(&leg);
  return urdf ? urdf->joint_names() : std::vector<std::string>{};
}

LimitNamer::LimitNamer(std::string contact, const FrictionCone& friction,
                       const Eigen::Matrix<double, 3, Eigen::Dynamic>& J, std::vector<std::string> joint_names)
    : contact_(std::move(contact)),
      frame_(friction.Frame()),
      face_mu_(friction.face_mu()),
      edges_(friction.edges),
      lower_(friction.f_min > 0.0),
      upper_(std::isfinite(friction.f_max)),
      joint_directions_(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, J.cols())),
      joint_names_(std::move(joint_names)) {
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const double length = J.col(j).norm();
    if (length > 0.0) joint_directions_.col(j) = J.col(j) / length;
  }
}

Limit LimitNamer::Identify(const Eigen::Vector3d& a) const {
  Limit limit;
  limit.name.reserve(contact_.size() + 40);
  limit.name = contact_;
  for (Eigen::Index j = 0; j < joint_directions_.cols(); ++j) {
    const Eigen::Vector3d u = joint_directions_.col(j);
    if (u.isZero(0.0)) continue;
    // τ_j = h_j − J_jᵀ f: the row −J_jᵀ f ≤ τ_max − h bounds it above.
    const bool at_max = (a + u).norm() <= kUnitNormalTolerance, at_min = (a - u).norm() <= kUnitNormalTolerance;
    if (!at_max && !at_min) continue;
    limit.kind = Limit::Kind::kJointTorque;
    limit.index = static_cast<int>(j);
    limit.upper = at_max;
    limit.name += ' ';
    if (static_cast<std::size_t>(j) < joint_names_.size()) {
      limit.name += joint_names_[static_cast<std::size_t>(j)];
    } else {
      limit.name += "joint ";
      limit.name += std::to_string(j);
    }
    limit.name += at_max ? " torque at its maximum" : " torque at its minimum";
    return limit;
  }
  const Eigen::Vector3d n = frame_.col(0);
  // A face's row is (u_k − μ'n) normalised, u_k at the angle 2πk/edges in
  // the tangent plane (FrictionCone::ToHPolytope): the face is the one
  // nearest a's tangential angle, if any.
  const double angle = std::atan2(a.dot(frame_.col(2)), a.dot(frame_.col(1)));
  const int k = (static_cast<int>(std::lround(angle * edges_ / (2.0 * std::numbers::pi))) % edges_ + edges_) % edges_;
  const double theta = 2.0 * std::numbers::pi * k / edges_;
  const Eigen::Vector3d face =
      (std::cos(theta) * frame_.col(1) + std::sin(theta) * frame_.col(2) - face_mu_ * n).normalized();
  if ((face - a).norm() <= kUnitNormalTolerance) {
    limit.kind = Limit::Kind::kFrictionFace;
    limit.index = k;
    limit.name += " friction face ";
    limit.name += std::to_string(k);
    return limit;
  }
  if ((lower_ && (a + n).norm() <= kUnitNormalTolerance) || (upper_ && (a - n).norm() <= kUnitNormalTolerance)) {
    limit.kind = Limit::Kind::kNormalForce;
    limit.upper = a.dot(n) > 0.0;
    limit.name += limit.upper ? " normal force at its maximum" : " normal force at its minimum";
    return limit;
  }
  limit.name += " force limit";
  return limit;
}

}  // namespace actpoly
