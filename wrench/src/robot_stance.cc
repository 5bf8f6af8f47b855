#include "actpoly/wrench/robot_stance.h"

#include <stdexcept>
#include <string>

namespace actpoly {

std::optional<std::vector<RobotContact>> MaybeRobotContacts(const Robot& robot, const std::vector<FootContact>& feet,
                                                            const FrictionCone& friction, bool include_leg_gravity,
                                                            std::string* why) {
  std::vector<RobotContact> contacts;
  for (const FootContact& foot : feet) {
    for (const RobotContact& c : contacts) {
      if (c.contact.name == foot.leg) throw std::invalid_argument("leg '" + foot.leg + "' is in the stance twice");
    }
    const LegModel& leg = robot.leg(foot.leg);
    IkResult ik = leg.InverseKinematics(foot.p_WF);
    if (!ik.ok()) {
      if (why != nullptr) *why = std::move(ik.message);
      return std::nullopt;
    }
    LegKinematics kinematics = leg.MakeKinematics();
    leg.Compute(ik.q, kinematics);
    const Eigen::VectorXd g = include_leg_gravity ? kinematics.g : Eigen::VectorXd::Zero(leg.num_joints());
    const Eigen::VectorXd tau_min = foot.tau_min.value_or(leg.tau_min());
    const Eigen::VectorXd tau_max = foot.tau_max.value_or(leg.tau_max());
    if (tau_min.size() != leg.num_joints() || tau_max.size() != leg.num_joints()) {
      throw std::invalid_argument("leg '" + foot.leg + "': torque limits must have " +
                                  std::to_string(leg.num_joints()) + " entries");
    }
    Contact contact{foot.leg, kinematics.p_WF, ActuationHRepresentation(kinematics.J_WF, g, tau_min, tau_max),
                    foot.friction.value_or(friction)};
    contacts.push_back(RobotContact{std::move(contact), ik.q, std::move(kinematics)});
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
