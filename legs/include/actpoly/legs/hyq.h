#pragma once

#include <Eigen/Core>
#include <memory>
#include <string_view>

#include "actpoly/legs/leg_model.h"

namespace actpoly {

/** HyQ's four legs. */
enum class HyQLegName { kLF, kRF, kLH, kRH };

/** "LF", "RF", "LH", "RH". */
std::string_view ToString(HyQLegName leg);

/** HyQ's published geometry (IIT; Semini et al., 2011), in m and rad. */
struct HyQGeometry {
  static constexpr double kHaaX = 0.3735;     ///< |x| of the HAA axis from the base origin
  static constexpr double kHaaY = 0.207;      ///< |y| of the HAA axis from the base origin
  static constexpr double kHaaToHfe = 0.08;   ///< HAA axis → HFE axis, along the leg
  static constexpr double kUpperLeg = 0.35;   ///< HFE → KFE
  static constexpr double kLowerLeg = 0.341;  ///< KFE → foot
};

/**
 * The analytic model of one HyQ leg (joints HAA, HFE, KFE), without link
 * masses (g(q) = 0).
 *
 * Conventions (base frame: x forward, y left, z up). With all joints at zero
 * the leg hangs straight down: HFE 0.08 m below the HAA axis, the foot
 * 0.08 + 0.35 + 0.341 m below it. HAA turns the leg about the base x axis,
 * positive towards the body's midline (about −x for the left legs, +x for the
 * right ones). HFE and KFE turn about the leg's y axis (after HAA), positive
 * swinging the foot backwards. With s = ∓1 (left/right), φ = s·q_HAA and
 *   v_x = −l₁ sin q_HFE − l₂ sin(q_HFE + q_KFE),
 *   v_z = −0.08 − l₁ cos q_HFE − l₂ cos(q_HFE + q_KFE),
 *   p_WF = p_HAA + (v_x, −v_z sin φ, v_z cos φ).
 *
 * Joint limits: HAA [−1.2217, 0.4363]; HFE front [−0.8727, 1.2217], hind
 * [−1.2217, 0.8727]; KFE front [−2.4435, −0.3491] (the knee bends
 * backwards), hind [0.3491, 2.4435] (forwards). Torque limits are symmetric,
 * ±tau_limit.
 *
 * Inverse kinematics is closed-form on the branch with the foot below the HAA
 * axis (v_z < 0) and the knee sign of the leg (front q_KFE < 0, hind > 0).
 */
class HyQLeg final : public LegModel {
 public:
  /** @throws std::invalid_argument for non-finite or negative torque limits. */
  HyQLeg(HyQLegName leg, const Eigen::Vector3d& tau_limit);

  HyQLegName leg() const { return leg_; }
  /** The HAA axis point p_HAA in the base frame. */
  const Eigen::Vector3d& p_WHaa() const { return p_WHaa_; }

 protected:
  void DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const final;
  std::unique_ptr<LegModel> DoClone() const final { return std::make_unique<HyQLeg>(*this); }
  IkResult DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const final;
  /** The HAA, HFE and KFE axis points. */
  Eigen::Matrix3Xd DoJointPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const final;

 private:
  HyQLegName leg_;
  Eigen::Vector3d p_WHaa_;
  double haa_sign_;   ///< s: −1 for left legs, +1 for right legs
  double knee_sign_;  ///< −1 for front legs (q_KFE < 0), +1 for hind legs
};

/** The default HyQ torque limits (HAA, HFE, KFE) used by the seed paper's
 * stance: 50, 100, 100 N·m. */
Eigen::Vector3d HyQDefaultTorqueLimits();

}  // namespace actpoly
