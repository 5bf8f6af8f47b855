#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/legs/robot.h"
#include "actpoly/legs/torque_speed.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

/** A foot of a robot on the ground: which leg, where (base frame W, m) or
 * at which measured joint angles q (rad), its friction cone when it differs
 * from the stance's default, and its joint-torque limits (N·m) when they
 * differ from the leg model's. */
struct FootContact {
  FootContact(std::string leg_name, const Eigen::Vector3d& position, std::optional<FrictionCone> cone = std::nullopt)
      : leg(std::move(leg_name)), p_WF(position), friction(std::move(cone)) {}
  /** The foot where joint angles q put it (forward kinematics, no IK). */
  static FootContact AtJointAngles(std::string leg_name, Eigen::VectorXd q,
                                   std::optional<FrictionCone> cone = std::nullopt) {
    FootContact foot(std::move(leg_name), Eigen::Vector3d::Zero(), std::move(cone));
    foot.q = std::move(q);
    return foot;
  }
  std::string leg;
  Eigen::Vector3d p_WF;              ///< ignored when q is given
  std::optional<Eigen::VectorXd> q;  ///< joint angles instead of the foot position
  /** Joint speeds q̇ (rad/s) and accelerations q̈ (rad/s²), when the leg
   * moves: its torques then carry h = M(q)q̈ + c(q, q̇) + g(q) (the seed's
   * Eq. 3) instead of g(q). Static (both zero) when not given. */
  std::optional<Eigen::VectorXd> qd, qdd;
  /** Per joint, torque limits that depend on the joint's speed: the limits
   * at qd replace tau_min and tau_max (the leg model's otherwise). */
  std::optional<std::vector<TorqueSpeedCurve>> torque_speed;
  std::optional<FrictionCone> friction;
  std::optional<Eigen::VectorXd> tau_min, tau_max;
};

/** The gravity vector the legs' own links feel, as MakeLegContact takes
 * it: `gravity_B` (the world's gravity in the base frame, R_WBᵀ g⃗) when
 * `include` is set, else zero. */
inline Eigen::Vector3d LegGravity(bool include, const Eigen::Vector3d& gravity_B) {
  return include ? gravity_B : Eigen::Vector3d::Zero();
}

/** A contact of a robot with what its kinematics gave: the joint angles
 * (IK) and the foot Jacobian and gravity torques there. */
struct RobotContact {
  Contact contact;
  Eigen::VectorXd q;
  LegKinematics kinematics;
};

/**
 * The contact of `leg` at `foot` (its name is the contact's): the joint
 * angles (inverse kinematics, or foot.q), the Jacobian and gravity torques
 * there, and the exact actuation H-rep τ_min ≤ h − Jᵀ f ≤ τ_max, h = g(q)
 * for a static leg and M(q)q̈ + c(q, q̇) + g(q) for a moving one (foot.qd,
 * foot.qdd); g(q) under `leg_gravity`, the gravity vector the base frame
 * sees (m/s²: R_WBᵀ g⃗, kDefaultGravity for a level base; zero leaves the
 * legs' own weight out). The torque limits are
 * foot.torque_speed's at foot.qd when given. std::nullopt when the IK finds
 * no configuration within the joint limits, or a joint turns (foot.qd) faster
 * than its speed limit (LegModel::qd_max) or than its torque-speed curve can
 * hold (its τ_max(q̇) < τ_min(q̇)), with the reason
 * in *why when why is not null. `scratch`, when not null and of this leg's
 * size (an earlier contact's kinematics, say), lends its storage to the
 * result's kinematics instead of a new LegModel::MakeKinematics().
 * @throws std::invalid_argument for joint angles of the wrong size or
 * outside the joint limits, torque limits of the wrong size, or a moving
 * leg whose model has no inertias (LegModel::ComputeDynamics).
 */
std::optional<RobotContact> MakeLegContact(const LegModel& leg, const FootContact& foot, const FrictionCone& friction,
                                           const Eigen::Vector3d& leg_gravity, std::string* why = nullptr,
                                           LegKinematics* scratch = nullptr);

/**
 * The contacts of `robot` standing on `feet`, each by MakeLegContact: inverse kinematics for each
 * foot, the Jacobian there, and the exact actuation H-rep
 * τ_min ≤ g(q) − Jᵀ f ≤ τ_max (g(q) under leg_gravity, as MakeLegContact).
 * @throws std::invalid_argument for an unknown leg, a leg used twice, torque
 * limits of the wrong size, or a foot its leg cannot reach (the IK's
 * message, with the numbers).
 */
std::vector<RobotContact> MakeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                            const FrictionCone& friction, const Eigen::Vector3d& leg_gravity);

/** MakeRobotContacts, with a foot out of reach (or reachable only outside
 * the joint limits) an expected outcome: std::nullopt, and the IK's message
 * in *why when why is not null. Unknown and repeated legs still throw. */
std::optional<std::vector<RobotContact>> MaybeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                                            const FrictionCone& friction,
                                                            const Eigen::Vector3d& leg_gravity,
                                                            std::string* why = nullptr);

/** The contacts of MakeRobotContacts, for a Stance. */
std::vector<Contact> Contacts(const std::vector<RobotContact>& robot_contacts);

}  // namespace actpoly
