#pragma once

// Which limit of a contact's force set a row is, named for a person.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/legs/leg_model.h"
#include "actpoly/wrench/friction_cone.h"

namespace actpoly {

/** The joint names a leg's limits are named by: its URDF joints', or none
 * (then "joint j"). */
std::vector<std::string> JointNames(const LegModel& leg);

/** Which limit of a contact a row is, and its name for a person. */
struct Limit {
  enum class Kind { kJointTorque, kFrictionFace, kNormalForce, kOther };
  Kind kind = Kind::kOther;
  int index = 0;       ///< the joint, or the friction face
  bool upper = false;  ///< a torque (or the normal force) at its maximum
  std::string name;
  /** The order limits are listed in: joint torques by joint (minimum
   * first), friction faces by face, normal-force bounds, anything else. */
  bool operator<(const Limit& other) const {
    if (kind != other.kind) return kind < other.kind;
    if (index != other.index) return index < other.index;
    return upper < other.upper;
  }
};

/** Names the limits of one contact (friction cone `friction`, foot
 * Jacobian J) by their rows' unit outward normals `a` (rows of
 * ContactSets::limits or of F's H-rep): "RH joint 2 torque at its maximum"
 * (a row ∓J_jᵀ f ≤ …), "LF friction face 3" (a face of the cone), "LF
 * normal force at its minimum" (the cone's f_min or f_max); "LF force
 * limit" when none matches. What every row is compared with is made once. */
class LimitNamer {
 public:
  LimitNamer(std::string contact, const FrictionCone& friction, const Eigen::Matrix<double, 3, Eigen::Dynamic>& J,
             std::vector<std::string> joint_names = {});
  Limit Identify(const Eigen::Vector3d& a) const;

 private:
  std::string contact_;
  Eigen::Matrix3d frame_;  ///< the cone's (n, t₁, t₂)
  double face_mu_;         ///< μ' of its faces
  int edges_;
  bool lower_, upper_;  ///< whether the cone bounds n·f below (f_min > 0) and above (f_max < ∞)
  Eigen::Matrix<double, 3, Eigen::Dynamic> joint_directions_;  ///< J's unit columns (zero where J's is)
  std::vector<std::string> joint_names_;
};

}  // namespace actpoly
