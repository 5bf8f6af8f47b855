#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "actpoly/geometry/tolerances.h"

namespace actpoly {

/** The gravity vector (m/s²) where none is given: standard gravity along
 * −z. A leg's gravity torques take the world's gravity as the base frame
 * sees it, R_WBᵀ g⃗, which is this only for a level base. */
inline const Eigen::Vector3d kDefaultGravity(0.0, 0.0, -9.81);

/** Scratch memory a leg model keeps per LegKinematics (a URDF leg's KDL
 * solvers, say): each model that needs one derives its own. */
struct LegWorkspace {
  virtual ~LegWorkspace() = default;
};

/**
 * What one leg's kinematics give at a configuration q, in caller storage: the
 * foot position p_WF, the 3×n linear foot Jacobian J_WF = ∂p_WF/∂q, the
 * gravity torques g(q) of the leg's own links under the gravity vector the
 * call was given (zero when the model has no masses) and, from
 * ComputeDynamics, the torques its motion needs without contact forces,
 * h = M(q)q̈ + c(q, q̇) + g(q) (Orsolino et al.'s Eq. 3 with the base held
 * fixed). All in the base frame W; m, rad, N·m.
 *
 * Make one with LegModel::MakeKinematics() and reuse it: LegModel::Compute
 * writes into it without allocating.
 */
struct LegKinematics {
  LegKinematics() = default;
  /** A copy holds the results, not the scratch: the copy's first Compute
   * makes its own, so that two copies never share it. */
  LegKinematics(const LegKinematics& other) : p_WF(other.p_WF), J_WF(other.J_WF), g(other.g), h(other.h) {}
  LegKinematics& operator=(const LegKinematics& other) {
    if (this != &other) {
      p_WF = other.p_WF;
      J_WF = other.J_WF;
      g = other.g;
      h = other.h;
      workspace.reset();
    }
    return *this;
  }
  LegKinematics(LegKinematics&&) = default;
  LegKinematics& operator=(LegKinematics&&) = default;
  ~LegKinematics() = default;

  Eigen::Vector3d p_WF = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_WF;
  Eigen::VectorXd g;
  Eigen::VectorXd h;  ///< M(q)q̈ + c(q, q̇) + g(q), set by ComputeDynamics
  /// The model's own scratch (a URDF leg's KDL solvers, say), or null: made
  /// by MakeKinematics() so that Compute does not allocate.
  std::unique_ptr<LegWorkspace> workspace;
};

/** Why inverse kinematics has no answer. */
enum class IkStatus {
  kOk,
  kOutOfReach,          ///< no configuration puts the foot there
  kOutsideJointLimits,  ///< the documented branch reaches it only outside the joint limits
  kNotConverged,        ///< a numerical solver stopped before reaching the target
};

/** The joint angles q with p(q) = p_WF, or why there are none. */
struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  Eigen::VectorXd q;      ///< the solution when status is kOk (else the best attempt, if any)
  double residual = 0.0;  ///< ‖p(q) − p_WF‖ in m
  std::string message;    ///< why it failed, with the numbers
  bool ok() const { return status == IkStatus::kOk; }
};

/**
 * An immutable model of one serial leg with n joints (docs/design.md §1): joint
 * limits q_min ≤ q ≤ q_max (rad), joint-torque limits τ_min ≤ τ ≤ τ_max
 * (N·m), forward kinematics, the linear foot Jacobian, gravity torques and
 * inverse kinematics.
 *
 * Non-virtual public interface: the public methods check sizes and finiteness
 * and call the protected DoXxx, which concrete models implement. A model is
 * const after construction and may be shared between threads; per-call state
 * lives in the caller's LegKinematics.
 */
class LegModel {
 public:
  virtual ~LegModel() = default;

  const std::string& name() const { return name_; }
  int num_joints() const { return static_cast<int>(q_min_.size()); }
  const Eigen::VectorXd& q_min() const { return q_min_; }
  const Eigen::VectorXd& q_max() const { return q_max_; }
  const Eigen::VectorXd& tau_min() const { return tau_min_; }
  const Eigen::VectorXd& tau_max() const { return tau_max_; }
  /** The joints' speed limits |q̇_j| ≤ qd_max_j (rad/s; ∞ where none). */
  const Eigen::VectorXd& qd_max() const { return qd_max_; }

  /** Storage sized for this leg. */
  LegKinematics MakeKinematics() const;

  /** Fills p_WF, J_WF and g at q, g for the gravity vector gravity
   * (m/s², base frame: the world's gravity as the base sees it, R_WBᵀ g⃗;
   * zero for no gravity torques).
   * @throws std::invalid_argument if q has the wrong size or a non-finite entry,
   * gravity a non-finite entry, or if out was not made by MakeKinematics()
   * of a leg with n joints. */
  void Compute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out,
               const Eigen::Vector3d& gravity = kDefaultGravity) const;

  /** Compute at q under gravity, and h = M(q)q̈ + c(q, q̇) + g(q) at the
   * joint speeds q̇ (rad/s) and accelerations q̈ (rad/s²). At q̇ = q̈ = 0,
   * h = g exactly (the static analysis).
   * @throws std::invalid_argument for wrong sizes or non-finite entries, and
   * for q̇ or q̈ ≠ 0 on a model without link inertias (has_inertia()). */
  void ComputeDynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                       const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Vector3d& gravity,
                       LegKinematics& out) const;

  /** This model with the torque limits τ_min ≤ τ ≤ τ_max (N·m) instead of
   * its own, all else the same (a copy: the original is unchanged).
   * @throws std::invalid_argument naming the leg and the entry for a size
   * other than the joints', a non-finite entry, or τ_min > τ_max. */
  std::shared_ptr<const LegModel> WithTorqueLimits(const Eigen::VectorXd& tau_min,
                                                   const Eigen::VectorXd& tau_max) const;

  /** The leg's links at q, for drawing: the points from its first joint to
   * the foot (3 × k, base frame, m; the foot last) — each joint's origin for
   * the analytic HyQ, each segment's frame for a URDF leg, the foot alone
   * for a model that knows only its foot (CallbackLeg).
   * @throws std::invalid_argument as Compute. */
  Eigen::Matrix3Xd LinkPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /** Whether the model knows M(q) and c(q, q̇) (a URDF leg with masses, a
   * CallbackLeg given them); without, only the static h = g is known. */
  bool has_inertia() const { return DoHasInertia(); }

  /** Joint angles within the joint limits that put the foot at p_WF (the
   * branch a model uses is documented on the model). `seed`, when given,
   * is where a numerical model starts first — the last sample's angles
   * along a motion, so that the search takes a few steps and stays on the
   * branch it was on; closed-form models ignore it.
   * @throws std::invalid_argument for a non-finite p_WF, or a seed of the
   * wrong size or with a non-finite entry. */
  [[nodiscard]] IkResult InverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed = nullptr) const;

  /** True when q_min ≤ q ≤ q_max entrywise, within tol rad. */
  bool WithinJointLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol = kJointLimitTolerance) const;

  /** Why the joint speeds qd exceed the speed limits — "joint 1 (lf_hfe)
   * turns at 13.2 rad/s, beyond its speed limit of 12 rad/s", the first
   * such joint — or "" when every |q̇_j| ≤ qd_max_j.
   * @throws std::invalid_argument for a qd of the wrong size. */
  std::string SpeedLimitViolation(const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  const std::vector<std::string>& joint_names = {}) const;

 protected:
  /** `qd_max` empty: no speed limits.
   * @throws std::invalid_argument naming the argument when the limits have
   * different sizes, are not finite (joint limits may be ±∞ only if the model
   * says so, speed limits ∞ for none), have a minimum above its maximum, or
   * a speed limit is not > 0. */
  LegModel(std::string name, Eigen::VectorXd q_min, Eigen::VectorXd q_max, Eigen::VectorXd tau_min,
           Eigen::VectorXd tau_max, Eigen::VectorXd qd_max = {});

  /** Scratch for LegKinematics::workspace; none by default. */
  virtual std::unique_ptr<LegWorkspace> DoMakeWorkspace() const { return nullptr; }
  /** p_WF and J_WF at q (the inverse kinematics' step, without g). */
  virtual void DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const = 0;
  /** out.g at q under gravity (checked finite), after DoCompute(q, out);
   * zero by default (a model without masses). */
  virtual void DoGravityTorques(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity,
                                LegKinematics& out) const;
  /** A copy of this model (its concrete type), for WithTorqueLimits. */
  virtual std::unique_ptr<LegModel> DoClone() const = 0;
  /** `seed`: checked, or null. */
  virtual IkResult DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const = 0;
  virtual bool DoHasInertia() const { return false; }
  /** The points before the foot (3 × k, k ≥ 0) of LinkPoints; none by default. */
  virtual Eigen::Matrix3Xd DoJointPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /** M(q)q̈ + c(q, q̇) (without g) after DoCompute(q, out); only called when
   * DoHasInertia(). */
  virtual Eigen::VectorXd DoInertialTorques(const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                                            const Eigen::Ref<const Eigen::VectorXd>& qdd, LegKinematics& out) const;

 private:
  std::string name_;
  Eigen::VectorXd q_min_, q_max_, tau_min_, tau_max_, qd_max_;
};

}  // namespace actpoly
