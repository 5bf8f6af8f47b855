#include "actpoly/legs/hyq.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

bool IsFront(HyQLegName leg) { return leg == HyQLegName::kLF || leg == HyQLegName::kRF; }
bool IsLeft(HyQLegName leg) { return leg == HyQLegName::kLF || leg == HyQLegName::kLH; }

Eigen::VectorXd LowerLimits(HyQLegName leg) {
  return IsFront(leg) ? Eigen::Vector3d(-1.2217, -0.8727, -2.4435) : Eigen::Vector3d(-1.2217, -1.2217, 0.3491);
}

Eigen::VectorXd UpperLimits(HyQLegName leg) {
  return IsFront(leg) ? Eigen::Vector3d(0.4363, 1.2217, -0.3491) : Eigen::Vector3d(0.4363, 0.8727, 2.4435);
}

Eigen::Vector3d CheckedTorqueLimit(const Eigen::Vector3d& tau_limit) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(tau_limit[i]) || tau_limit[i] < 0.0) {
      std::ostringstream message;
      message << "tau_limit[" << i << "] = " << tau_limit[i] << " must be finite and non-negative";
      throw std::invalid_argument(message.str());
    }
  }
  return tau_limit;
}

}  // namespace

std::string_view ToString(HyQLegName leg) {
  switch (leg) {
    case HyQLegName::kLF: return "LF";
    case HyQLegName::kRF: return "RF";
    case HyQLegName::kLH: return "LH";
    case HyQLegName::kRH: return "RH";
  }
  return "?";
}

Eigen::Vector3d HyQDefaultTorqueLimits() { return {50.0, 100.0, 100.0}; }

HyQLeg::HyQLeg(HyQLegName leg, const Eigen::Vector3d& tau_limit)
    : LegModel(std::string(ToString(leg)), LowerLimits(leg), UpperLimits(leg), -CheckedTorqueLimit(tau_limit),
               tau_limit),
      leg_(leg),
      p_WHaa_((IsFront(leg) ? 1.0 : -1.0) * HyQGeometry::kHaaX, (IsLeft(leg) ? 1.0 : -1.0) * HyQGeometry::kHaaY, 0.0),
      haa_sign_(IsLeft(leg) ? -1.0 : 1.0),
      knee_sign_(IsFront(leg) ? -1.0 : 1.0) {}

void HyQLeg::DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const {
  constexpr double l1 = HyQGeometry::kUpperLeg;
  constexpr double l2 = HyQGeometry::kLowerLeg;
  const double phi = haa_sign_ * q[0];
  const double s_phi = std::sin(phi), c_phi = std::cos(phi);
  const double s1 = std::sin(q[1]), c1 = std::cos(q[1]);
  const double s12 = std::sin(q[1] + q[2]), c12 = std::cos(q[1] + q[2]);
  const double vx = -l1 * s1 - l2 * s12;
  const double vz = -HyQGeometry::kHaaToHfe - l1 * c1 - l2 * c12;
  out.p_WF = p_WHaa_ + Eigen::Vector3d(vx, -vz * s_phi, vz * c_phi);
  // ∂/∂q_HAA = s·∂/∂φ; the sagittal columns are R_x(φ)·∂v/∂q.
  out.J_WF.col(0) << 0.0, -haa_sign_ * vz * c_phi, -haa_sign_ * vz * s_phi;
  const double dvx1 = -l1 * c1 - l2 * c12, dvz1 = l1 * s1 + l2 * s12;
  const double dvx2 = -l2 * c12, dvz2 = l2 * s12;
  out.J_WF.col(1) << dvx1, -dvz1 * s_phi, dvz1 * c_phi;
  out.J_WF.col(2) << dvx2, -dvz2 * s_phi, dvz2 * c_phi;
}

Eigen::Matrix3Xd HyQLeg::DoJointPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const double phi = haa_sign_ * q[0];
  const double s_phi = std::sin(phi), c_phi = std::cos(phi);
  // In the leg plane, rotated by φ about x: the HFE below the HAA, the KFE
  // one thigh further.
  const auto in_plane = [&](double vx, double vz) -> Eigen::Vector3d {
    return p_WHaa_ + Eigen::Vector3d(vx, -vz * s_phi, vz * c_phi);
  };
  Eigen::Matrix3Xd points(3, 3);
  points << p_WHaa_, in_plane(0.0, -HyQGeometry::kHaaToHfe),
      in_plane(-HyQGeometry::kUpperLeg * std::sin(q[1]),
               -HyQGeometry::kHaaToHfe - HyQGeometry::kUpperLeg * std::cos(q[1]));
  return points;
}

IkResult HyQLeg::DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd*) const {
  constexpr double l1 = HyQGeometry::kUpperLeg;
  constexpr double l2 = HyQGeometry::kLowerLeg;
  IkResult result;
  result.q.setZero(3);
  const Eigen::Vector3d d = p_WF - p_WHaa_;
  const double r = std::hypot(d.y(), d.z());  // distance from the HAA axis, = −v_z
  if (r <= HyQGeometry::kHaaToHfe) {
    std::ostringstream message;
    result.status = IkStatus::kOutOfReach;
    message << "leg " << name() << ": foot (" << p_WF.transpose() << ") m is " << r
            << " m from the HAA axis, not beyond the HAA-HFE offset " << HyQGeometry::kHaaToHfe << " m";
    result.message = message.str();
    return result;
  }
  const double phi = std::atan2(d.y(), -d.z());
  // In the leg plane, (X, Y) = (−v_x, −v_z − 0.08) = (l₁ sin q₁ + l₂ sin q₁₂, l₁ cos q₁ + l₂ cos q₁₂).
  const double X = -d.x(), Y = r - HyQGeometry::kHaaToHfe;
  const double distance = std::hypot(X, Y);
  const double cos_knee = (X * X + Y * Y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (cos_knee > 1.0 || cos_knee < -1.0) {
    std::ostringstream message;
    result.status = IkStatus::kOutOfReach;
    message << "leg " << name() << ": foot (" << p_WF.transpose() << ") m is " << distance
            << " m from the HFE axis, outside the reachable range [" << std::abs(l1 - l2) << ", " << l1 + l2 << "] m";
    result.message = message.str();
    return result;
  }
  const double q2 = knee_sign_ * std::acos(cos_knee);
  const double q1 = std::atan2(X, Y) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  result.q << haa_sign_ * phi, q1, q2;
  LegKinematics kinematics = MakeKinematics();
  DoCompute(result.q, kinematics);
  result.residual = (kinematics.p_WF - p_WF).norm();
  if (!WithinJointLimits(result.q, kJointLimitTolerance)) {
    std::ostringstream message;
    result.status = IkStatus::kOutsideJointLimits;
    message << "leg " << name() << ": foot (" << p_WF.transpose() << ") m needs q = (" << result.q.transpose()
            << ") rad, outside the joint limits [" << q_min().transpose() << "] .. [" << q_max().transpose() << "]";
    result.message = message.str();
    return result;
  }
  result.status = IkStatus::kOk;
  return result;
}

}  // namespace actpoly
