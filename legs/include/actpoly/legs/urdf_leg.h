#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "actpoly/legs/leg_model.h"
#include "actpoly/legs/robot.h"

namespace actpoly {

/** The largest URDF file read: a robot's description is kilobytes. */
inline constexpr std::size_t kMaxUrdfBytes = 64u << 20;

/**
 * A parsed URDF robot description (urdfdom), from which UrdfLeg reads legs.
 * Cheap to copy: copies share the parsed model.
 */
class UrdfDescription {
 public:
  /** @throws std::invalid_argument naming the file when it cannot be read,
   * is larger than kMaxUrdfBytes, is not a valid URDF (with urdfdom's
   * reason), or gives a link a non-finite or negative mass or a non-finite
   * inertia. */
  static UrdfDescription FromFile(const std::string& path);
  /** The same for URDF text; `source` names it in error messages. */
  static UrdfDescription FromString(const std::string& xml, const std::string& source = "<urdf string>");

  const std::string& robot_name() const;
  /** Where it came from (the path, or the source given). */
  const std::string& source() const;
  /** The sum of every link's mass (kg). */
  double total_mass() const;

  struct Model;  ///< urdfdom's model, kept out of this header

 private:
  explicit UrdfDescription(std::shared_ptr<const Model> model) : model_(std::move(model)) {}
  std::shared_ptr<const Model> model_;
  friend class UrdfLeg;
};

/**
 * One leg of a URDF robot: the serial chain from `base_link` (the base frame
 * W) down the kinematic tree to `foot_link`, whose origin is the foot point.
 *
 * Kinematics and dynamics by Orocos KDL: foot position by
 * ChainFkSolverPos_recursive, J_WF from ChainJntToJacSolver (its linear
 * rows: reference point at the foot, base-frame axes), g(q) by
 * ChainDynParam::JntToGravity from the links' masses and centres of mass —
 * per axis of the gravity vector the call gives (g is linear in it), one
 * evaluation per nonzero component.
 * Fixed joints are folded into the chain; links hanging off the chain by
 * fixed joints count towards its masses. Revolute, continuous (limits ±∞) and
 * prismatic joints, with axes in any direction; joint limits, the torque
 * limits ±effort and the speed limits (velocity, when > 0) come from each
 * joint's <limit>.
 *
 * Inverse kinematics solves min ½‖p(q) − p_WF‖² within the joint limits with
 * NLopt (SLSQP, analytic gradient Jᵀ(p − p_WF)) from the seed when one is
 * given (after at most eight Gauss–Newton steps from it, which suffice when
 * it is near a solution), then from the middle of the joint range and
 * further deterministic starts; it reports kNotConverged
 * with NLopt's status and the residual when none gets within 1e-10 m. For a
 * redundant leg (n > 3) it returns one of the solutions.
 */
class UrdfLeg final : public LegModel {
 public:
  /** @throws std::invalid_argument when a link is missing (listing the
   * links), `foot_link` is not below `base_link` (no serial path down the
   * tree), the chain has a floating or planar joint, or a moving joint has no
   * positive effort limit. */
  UrdfLeg(const UrdfDescription& urdf, std::string name, const std::string& base_link, const std::string& foot_link);

  /** The moving joints from base to foot, in q's order. */
  const std::vector<std::string>& joint_names() const;
  /** The mass of the links the leg moves: those after its first moving
   * joint (kg). */
  double mass() const;

  struct Chain;  ///< KDL's chain, kept out of this header (legs/src/urdf_chain.h)
  const Chain& chain() const { return *chain_; }

 protected:
  std::unique_ptr<LegWorkspace> DoMakeWorkspace() const final;
  void DoCompute(const Eigen::Ref<const Eigen::VectorXd>& q, LegKinematics& out) const final;
  void DoGravityTorques(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity,
                        LegKinematics& out) const final;
  std::unique_ptr<LegModel> DoClone() const final { return std::make_unique<UrdfLeg>(*this); }
  IkResult DoInverseKinematics(const Eigen::Vector3d& p_WF, const Eigen::VectorXd* seed) const final;
  /** The frame at the end of each segment before the foot's (KDL's
   * ChainFkSolverPos_recursive to each). */
  Eigen::Matrix3Xd DoJointPoints(const Eigen::Ref<const Eigen::VectorXd>& q) const final;
  bool DoHasInertia() const final;
  /** KDL's joint-space inertia M(q) (ChainDynParam::JntToMass) times q̈,
   * plus its Coriolis and centrifugal torques c(q, q̇) (JntToCoriolis). */
  Eigen::VectorXd DoInertialTorques(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                    const Eigen::Ref<const Eigen::VectorXd>& qdd, LegKinematics& out) const final;

 private:
  UrdfLeg(std::shared_ptr<const Chain> chain, std::string name);
  std::shared_ptr<const Chain> chain_;
};

/** A robot whose legs are the chains from `base_link` to each foot link of
 * `feet` (leg name, foot link), with the URDF's total mass.
 * @throws std::invalid_argument as UrdfLeg does, or for no feet. */
Robot MakeUrdfRobot(const UrdfDescription& urdf, const std::string& base_link,
                    const std::vector<std::pair<std::string, std::string>>& feet);

}  // namespace actpoly
