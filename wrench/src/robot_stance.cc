#include "actpoly/wrench/robot_stance.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace actpoly {

std::optional<RobotContact> MakeLegContact(const LegModel& leg, const FootContact& foot, const FrictionCone& friction,
                                           const Eigen::Vector3d& leg_gravity, std::string* why,
                                           LegKinematics* scratch) {
  Eigen::VectorXd q;
  if (foot.q) {
    if (foot.q->size() != leg.num_joints() || !leg.WithinJointLimits(*foot.q)) {
      std::ostringstream message;
      message << "joint_positions (" << foot.q->transpose() << ") must be " << leg.num_joints() << " angles within ["
              << leg.q_min().transpose() << "] … [" << leg.q_max().transpose() << "]";
      throw std::invalid_argument(message.str());
    }
    q = *foot.q;
  } else {
    IkResult ik = leg.InverseKinematics(foot.p_WF);
    if (!ik.ok()) {
      if (why != nullptr) *why = std::move(ik.message);
      return std::nullopt;
    }
    q = std::move(ik.q);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(leg.num_joints());
  const Eigen::VectorXd& qd = foot.qd ? *foot.qd : zero;
  if (foot.qd) {
    const std::string too_fast = leg.SpeedLimitViolation(qd);
    if (!too_fast.empty()) {
      if (why != nullptr) *why = "leg '" + foot.leg + "': " + too_fast;
      return std::nullopt;
    }
  }
  const bool reuse =
      scratch != nullptr && scratch->J_WF.cols() == leg.num_joints() && scratch->g.size() == leg.num_joints();
  LegKinematics kinematics = reuse ? std::move(*scratch) : leg.MakeKinematics();
  leg.ComputeDynamics(q, qd, foot.qdd ? *foot.qdd : zero, leg_gravity, kinematics);
  // The limits as given, or as the motors allow at these speeds.
  const Eigen::VectorXd& given_min = foot.tau_min ? *foot.tau_min : leg.tau_min();
  const Eigen::VectorXd& given_max = foot.tau_max ? *foot.tau_max : leg.tau_max();
  Eigen::VectorXd at_speed_min, at_speed_max;
  if (foot.torque_speed) {
    if (static_cast<int>(foot.torque_speed->size()) != leg.num_joints()) {
      throw std::invalid_argument("leg '" + foot.leg + "': torque_speed must have a curve per joint, " +
                                  std::to_string(leg.num_joints()) + ", not " +
                                  std::to_string(foot.torque_speed->size()));
    }
    at_speed_min = given_min;
    at_speed_max = given_max;
    TorqueLimitsAtSpeed(*foot.torque_speed, qd, at_speed_min, at_speed_max);
    for (int j = 0; j < leg.num_joints(); ++j) {
      if (at_speed_max[j] >= at_speed_min[j]) continue;
      if (why != nullptr) {
        std::ostringstream message;
        message << "leg '" << foot.leg << "': joint " << j << " at " << qd[j]
                << " rad/s turns faster than its motor holds (tau_max = " << at_speed_max[j]
                << " < tau_min = " << at_speed_min[j] << " N·m)";
        *why = message.str();
      }
      return std::nullopt;
    }
  }
  const Eigen::VectorXd& tau_min = foot.torque_speed ? at_speed_min : given_min;
  const Eigen::VectorXd& tau_max = foot.torque_speed ? at_speed_max : given_max;
  if (tau_min.size() != leg.num_joints() || tau_max.size() != leg.num_joints()) {
    throw std::invalid_argument("leg '" + foot.leg + "': torque limits must have " + std::to_string(leg.num_joints()) +
                                " entries");
  }
  HPolytope P = ActuationHRepresentation(kinematics.J_WF, kinematics.h, tau_min, tau_max);
  Contact contact{foot.leg, kinematics.p_WF, std::move(P), foot.friction.value_or(friction)};
  return RobotContact{std::move(contact), std::move(q), std::move(kinematics)};
}

std::optional<std::vector<RobotContact>> MaybeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                                            const FrictionCone& friction,
                                                            const Eigen::Vector3d& leg_gravity, std::string* why) {
  std::vector<RobotContact> contacts;
  for (const FootContact& foot : feet) {
    for (const RobotContact& c : contacts) {
      if (c.contact.name == foot.leg) throw std::invalid_argument("leg '" + foot.leg + "' is in the stance twice");
    }
    std::optional<RobotContact> contact = MakeLegContact(robot.leg(foot.leg), foot, friction, leg_gravity, why);
    if (!contact) return std::nullopt;
    contacts.push_back(std::move(*contact));
  }
  return contacts;
}

std::vector<RobotContact> MakeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                            const FrictionCone& friction, const Eigen::Vector3d& leg_gravity) {
  std::string why;
  std::optional<std::vector<RobotContact>> contacts = MaybeRobotContacts(robot, feet, friction, leg_gravity, &why);
  if (!contacts) throw std::invalid_argument(why);
  return std::move(*contacts);
}

std::vector<Contact> Contacts(const std::vector<RobotContact>& robot_contacts) {
  std::vector<Contact> contacts;
  for (const RobotContact& c : robot_contacts) contacts.push_back(c.contact);
  return contacts;
}

}  // namespace actpoly
