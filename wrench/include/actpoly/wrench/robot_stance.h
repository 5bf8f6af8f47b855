#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/legs/robot.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

/** A foot of a robot on the ground: which leg, where (base frame W, m), its
 * friction cone when it differs from the stance's default, and its joint-
 * torque limits (N·m) when they differ from the leg model's. */
struct FootContact {
  FootContact(std::string leg_name, const Eigen::Vector3d& position, std::optional<FrictionCone> cone = std::nullopt)
      : leg(std::move(leg_name)), p_WF(position), friction(std::move(cone)) {}
  std::string leg;
  Eigen::Vector3d p_WF;
  std::optional<FrictionCone> friction;
  std::optional<Eigen::VectorXd> tau_min, tau_max;
};

/** A contact of a robot with what its kinematics gave: the joint angles
 * (IK) and the foot Jacobian and gravity torques there. */
struct RobotContact {
  Contact contact;
  Eigen::VectorXd q;
  LegKinematics kinematics;
};

/**
 * The contacts of `robot` standing on `feet`: inverse kinematics for each
 * foot, the Jacobian there, and the exact actuation H-rep
 * τ_min ≤ g(q) − Jᵀ f ≤ τ_max (g(q) only when include_leg_gravity).
 * @throws std::invalid_argument for an unknown leg, a leg used twice, torque
 * limits of the wrong size, or a foot its leg cannot reach (the IK's
 * message, with the numbers).
 */
std::vector<RobotContact> MakeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                            const FrictionCone& friction, bool include_leg_gravity);

/** MakeRobotContacts, with a foot out of reach (or reachable only outside
 * the joint limits) an expected outcome: std::nullopt, and the IK's message
 * in *why when why is not null. Unknown and repeated legs still throw. */
std::optional<std::vector<RobotContact>> MaybeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                                            const FrictionCone& friction, bool include_leg_gravity,
                                                            std::string* why = nullptr);

/** The contacts of MakeRobotContacts, for a Stance. */
std::vector<Contact> Contacts(const std::vector<RobotContact>& robot_contacts);

}  // namespace actpoly
