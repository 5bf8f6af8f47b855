#pragma once

#include <Eigen/Core>
#include <functional>

#include "actpoly/legs/leg_model.h"

namespace actpoly {

/**
 * A leg given by the user's functions: the "plug in your own Jacobian" path
 * (and the one the Python bindings use).
 *
 * foot_position(q) returns p_WF (base frame, m); foot_jacobian(q) the 3×n
 * J_WF = ∂p_WF/∂q; gravity_torques(q, gravity), optional, the leg's own
 * gravity torques g(q) under the gravity vector `gravity` (base frame,
 * m/s²; N·m, zero if not given); inertial_torques(q, q̇, q̈),
 * optional, M(q)q̈ + c(q, q̇) (N·m; without it only the static h = g is
 * known). Inverse kinematics is numerical: a
 * Levenberg–Marquardt iteration on ‖p(q) − p_WF‖² projected onto the joint
 * limits, started from the seed InverseKinematics is given, else from the
 * middle of the joint range (or `ik_seed` when one is set); it reports kNotConverged with the residual when it stalls
 * above 1e-10 m.
 */
class CallbackLeg final : public LegModel {
 public:
  using Position = std::function<Eigen::Vector3d(const Eigen::VectorXd& q)>;
  using Jacobian = std::function<Eigen::MatrixXd(const Eigen::VectorXd& q)>;
  using GravityTorques = std::function<Eigen::VectorXd(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity)>;
  using InertialTorques =
      std::function<Eigen::VectorXd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd)>;

  /** @throws std::invalid_argument for empty functions or bad limits. */
  CallbackLeg(std::string name, Position foot_position, Jacobian foot_jacobian, Eigen::VectorXd q_min,
              Eigen::VectorXd q_max, Eigen::VectorXd tau_min, Eigen::VectorXd tau_max,
              GravityTorques gravity_torques = nullptr, InertialTorques inertial_torques = nullptr);

  /** Where the numerical IK starts; defaults to the middle of the joint range. */
  void set_ik_seed(Eigen::VectorXd q);

 protected:
  /** @throws std::invalid_argument when a callback returns the wrong size or a
   * non-finite value (naming the callback). */
  void DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const final;
  void DoGravityTorques(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity,
                        LegKinematics& out) const final;
  std::unique_ptr<LegModel> DoClone() const final { return std::make_unique<CallbackLeg>(*this); }
  IkResult DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const final;
  bool DoHasInertia() const final { return static_cast<bool>(inertial_torques_); }
  Eigen::VectorXd DoInertialTorques(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                    const Eigen::Ref<const Eigen::VectorXd>& qdd, LegKinematics& out) const final;

 private:
  Position foot_position_;
  Jacobian foot_jacobian_;
  GravityTorques gravity_torques_;
  InertialTorques inertial_torques_;
  Eigen::VectorXd ik_seed_;
};

}  // namespace actpoly
