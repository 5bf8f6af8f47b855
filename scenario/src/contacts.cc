#include <stdexcept>
#include <string>

#include "actpoly/scenario/scenario.h"
#include "actpoly/wrench/actuation_polytope.h"

namespace actpoly {

FootContact FootOf(const ScenarioContact& c) {
  FootContact foot = c.joint_positions ? FootContact::AtJointAngles(c.leg, *c.joint_positions, c.friction)
                                       : FootContact(c.leg, *c.position, c.friction);
  foot.tau_min = c.torque_min;
  foot.tau_max = c.torque_max;
  return foot;
}

std::vector<ResolvedContact> ResolveContacts(const Scenario& scenario) {
  std::vector<ResolvedContact> resolved;
  for (std::size_t i = 0; i < scenario.contacts.size(); ++i) {
    const ScenarioContact& c = scenario.contacts[i];
    const std::string where = scenario.source + ": contacts[" + std::to_string(i) + "] (leg '" + c.leg + "'): ";
    for (const ResolvedContact& r : resolved) {
      if (r.contact.name == c.leg) throw std::invalid_argument(where + "the leg is in the stance twice");
    }
    if (!scenario.robot) {
      const Eigen::VectorXd g = c.gravity_torques.value_or(Eigen::VectorXd::Zero(c.jacobian->cols()));
      resolved.push_back(ResolvedContact{
          Contact{c.leg, *c.position, ActuationHRepresentation(*c.jacobian, g, *c.torque_min, *c.torque_max),
                  c.friction},
          Eigen::VectorXd(), *c.jacobian});
      continue;
    }
    std::string why;
    std::optional<RobotContact> contact;
    try {
      contact = MakeLegContact(scenario.robot->leg(c.leg), FootOf(c), c.friction,
                               LegGravity(scenario.include_leg_gravity, scenario.gravity), &why);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(where + error.what());
    }
    if (!contact) throw std::invalid_argument(where + why);
    resolved.push_back(ResolvedContact{std::move(contact->contact), std::move(contact->q), contact->kinematics.J_WF});
  }
  return resolved;
}

}  // namespace actpoly
