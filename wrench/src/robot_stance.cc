#include "actpoly/wrench/robot_stance.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace actpoly {

std::optional<RobotContact> MakeLegContact(const LegModel& leg, const FootContact& foot, const FrictionCone& friction,
                                           bool include_leg_gravity, std::string* why) {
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
  if (foot.qd) {
    const std::string too_fast = leg.SpeedLimitViolation(*foot.qd);
    if (!too_fast.empty()) {
      if (why != nullptr) *why = "leg '" + foot.leg + "': " + too_fast;
      return std::nullopt;
    }
  }
  LegKinematics kinematics = leg.MakeKinematics();
  leg.ComputeDynamics(q, foot.qd.value_or(zero), foot.qdd.value_or(zero), kinematics);
  const Eigen::VectorXd h = include_leg_gravity ? kinematics.h : Eigen::VectorXd(kinematics.h - kinematics.g);
  Eigen::VectorXd tau_min = foot.tau_min.value_or(leg.tau_min());
  Eigen::VectorXd tau_max = foot.tau_max.value_or(leg.tau_max());
  if (foot.torque_speed) {
    if (static_cast<int>(foot.torque_speed->size()) != leg.num_joints()) {
      throw std::invalid_argument("leg '" + foot.leg + "': torque_speed must have a curve per joint, " +
                                  std::to_string(leg.num_joints()) + ", not " +
                                  std::to_string(foot.torque_speed->size()));
    }
    TorqueLimitsAtSpeed(*foot.torque_speed, foot.qd.value_or(zero), tau_min, tau_max);
    for (int j = 0; j < leg.num_joints(); ++j) {
      if (tau_max[j] >= tau_min[j]) continue;
      if (why != nullptr) {
        std::ostringstream message;
        message << "leg '" << foot.leg << "': joint " << j << " at " << foot.qd.value_or(zero)[j]
                << " rad/s turns faster than its motor holds (tau_max = " << tau_max[j] << " < tau_min = " << tau_min[j]
                << " N·m)";
        *why = message.str();
      }
      return std::nullopt;
    }
  }
  if (tau_min.size() != leg.num_joints() || tau_max.size() != leg.num_joints()) {
    throw std::invalid_argument("leg '" + foot.leg + "': torque limits must have " + std::to_string(leg.num_joints()) +
                                " entries");
  }
  Contact contact{foot.leg, kinematics.p_WF, ActuationHRepresentation(kinematics.J_WF, h, tau_min, tau_max),
                  foot.friction.value_or(friction)};
  return RobotContact{std::move(contact), std::move(q), std::move(kinematics)};
}

std::optional<std::vector<RobotContact>> MaybeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                                            const FrictionCone& friction, bool include_leg_gravity,
                                                            std::string* why) {
  std::vector<RobotContact> contacts;
  for (const FootContact& foot : feet) {
    for (const RobotContact& c : contacts) {
      if (c.contact.name == foot.leg) throw std::invalid_argument("leg '" + foot.leg + "' is in the stance twice");
    }
    std::optional<RobotContact> contact = MakeLegContact(robot.leg(foot.leg), foot, friction, include_leg_gravity, why);
    if (!contact) return std::nullopt;
    contacts.push_back(std::move(*contact));
  }
  return contacts;
}

std::vector<RobotContact> MakeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                            const FrictionCone& friction, bool include_leg_gravity) {
  std::string why;
  std::optional<std::vector<RobotContact>> contacts =
      MaybeRobotContacts(robot, feet, friction, include_leg_gravity, &why);
  if (!contacts) throw std::invalid_argument(why);
  return std::move(*contacts);
}

std::vector<Contact> Contacts(const std::vector<RobotContact>& robot_contacts) {
  std::vector<Contact> contacts;
  for (const RobotContact& c : robot_contacts) contacts.push_back(c.contact);
  return contacts;
}

}  // namespace actpoly
