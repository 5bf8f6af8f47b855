#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "actpoly/scenario/scenario.h"
#include "eigen_json.h"

namespace actpoly {

using internal::Json;
using internal::JsonList;
using internal::JsonRows;

std::string ScenarioJson(const Scenario& scenario) {
  Json out;
  if (scenario.robot) out["robot"] = Json::parse(scenario.robot_json);
  if (scenario.mass) out["mass"] = *scenario.mass;
  out["com"] = JsonList(scenario.com);
  out["gravity"] = JsonList(scenario.gravity);
  out["reference_point"] = JsonList(scenario.reference_point);
  out["include_leg_gravity"] = scenario.include_leg_gravity;
  out["backend"] = scenario.backend;
  Json contacts = Json::array();
  for (const ScenarioContact& c : scenario.contacts) {
    Json contact{{"leg", c.leg}};
    if (c.position) contact["position"] = JsonList(*c.position);
    if (c.joint_positions) contact["joint_positions"] = JsonList(*c.joint_positions);
    if (c.jacobian) contact["jacobian"] = JsonRows(*c.jacobian);
    if (c.gravity_torques) contact["gravity_torques"] = JsonList(*c.gravity_torques);
    Eigen::VectorXd tau_min, tau_max;
    if (scenario.robot) {
      const LegModel& leg = scenario.robot->leg(c.leg);
      tau_min = c.torque_min.value_or(leg.tau_min());
      tau_max = c.torque_max.value_or(leg.tau_max());
    } else {
      tau_min = *c.torque_min;
      tau_max = *c.torque_max;
    }
    contact["torque_min"] = JsonList(tau_min);
    contact["torque_max"] = JsonList(tau_max);
    contact["normal"] = JsonList(c.friction.normal);
    contact["mu"] = c.friction.mu;
    contact["cone_edges"] = c.friction.edges;
    contact["approximation"] = std::string(ToString(c.friction.approximation));
    contact["f_min"] = c.friction.f_min;
    if (std::isfinite(c.friction.f_max)) contact["f_max"] = c.friction.f_max;
    contacts.push_back(std::move(contact));
  }
  out["contacts"] = std::move(contacts);
  Json queries{{"optimise_stance", scenario.queries.optimise_stance}};
  Json wrenches = Json::array(), coms = Json::array();
  for (const Wrench& w : scenario.queries.wrenches) wrenches.push_back(JsonList(w));
  for (const Eigen::Vector3d& com : scenario.queries.com_positions) coms.push_back(JsonList(com));
  queries["wrenches"] = std::move(wrenches);
  queries["com_positions"] = std::move(coms);
  if (scenario.queries.region_height) queries["feasible_region"] = Json{{"height", *scenario.queries.region_height}};
  out["queries"] = std::move(queries);
  return out.dump(2) + "\n";
}

void SaveScenario(const std::string& json_text, const std::string& path) {
  (void)ParseScenario(json_text, path, std::filesystem::path(path).parent_path().string());
  std::ofstream file(path);
  file << json_text;
  if (!file) throw std::invalid_argument("scenario file '" + path + "' cannot be written");
}

}  // namespace actpoly
