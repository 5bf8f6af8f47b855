#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/internal/validation.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/scenario/scenario.h"
#include "json_node.h"
#include "reader_parts.h"

namespace actpoly {

using internal::Json;
using internal::Node;
using internal::ReadFriction;
using internal::ReadRobot;

namespace {

// One contact, its torque limits from the top-level list when a robotless
// contact does not give its own.
ScenarioContact ReadContact(const Node& node, const Scenario& scenario, const FrictionCone& defaults,
                            const std::optional<Node>& torque_limits) {
  node.ExpectObject({"leg", "position", "joint_positions", "normal", "mu", "cone_edges", "approximation", "f_min",
                     "f_max", "jacobian", "torque_min", "torque_max", "gravity_torques"});
  ScenarioContact contact;
  contact.leg = node["leg"].String();
  if (contact.leg.empty()) node["leg"].Fail("must name the leg or the contact, got \"\"");
  contact.friction = ReadFriction(node, defaults);
  if (auto p = node.Find("position")) contact.position = p->Vector(3);
  if (auto q = node.Find("joint_positions")) contact.joint_positions = q->Vector();
  if (auto J = node.Find("jacobian")) contact.jacobian = J->Matrix(3);
  if (auto lo = node.Find("torque_min")) contact.torque_min = lo->Vector();
  if (auto hi = node.Find("torque_max")) contact.torque_max = hi->Vector();
  if (auto g = node.Find("gravity_torques")) contact.gravity_torques = g->Vector();
  if (scenario.robot) {
    if (contact.jacobian || contact.gravity_torques) {
      node.Fail("a robot's contact takes position or joint_positions, not jacobian or gravity_torques");
    }
    if (contact.position.has_value() == contact.joint_positions.has_value()) {
      node.Fail("give exactly one of position (for IK) and joint_positions");
    }
  } else {
    node.Require("jacobian", "required without a robot");
    node.Require("position", "required without a robot");
    if (contact.joint_positions) node.Fail("joint_positions needs a robot");
    const int n = static_cast<int>(contact.jacobian->cols());
    // Symmetric torque limits from the top-level list when not given here.
    if (torque_limits && torque_limits->IsArray()) {
      const Eigen::VectorXd tau = torque_limits->Vector(n);
      if (!contact.torque_max) contact.torque_max = tau;
      if (!contact.torque_min) contact.torque_min = -tau;
    }
    if (!contact.torque_min) node.Require("torque_min", "required without a robot or a torque_limits list");
    if (!contact.torque_max) node.Require("torque_max", "required without a robot or a torque_limits list");
    for (const auto& [name, v] :
         {std::pair{"torque_min", contact.torque_min}, std::pair{"torque_max", contact.torque_max},
          std::pair{"gravity_torques", contact.gravity_torques}}) {
      if (v && v->size() != n) {
        node[name].Fail("must have " + std::to_string(n) + " entries (the Jacobian's columns)");
      }
    }
  }
  if (contact.torque_min && contact.torque_max && (contact.torque_min->array() > contact.torque_max->array()).any()) {
    node.Fail("torque_min exceeds torque_max");
  }
  return contact;
}

// The queries, each checked against what it needs (a mass, a robot).
void ReadQueries(const Node& queries, const Node& root, Scenario& scenario) {
  queries.ExpectObject({"wrenches", "com_positions", "feasible_region", "optimise_stance"});
  if (auto wrenches = queries.Find("wrenches")) {
    for (const Node& w : wrenches->Items()) scenario.queries.wrenches.push_back(w.Vector(6));
  }
  if (auto coms = queries.Find("com_positions")) {
    for (const Node& c : coms->Items()) {
      scenario.queries.com_positions.push_back(c.Vector(3));
      // The required wrench m(a − g⃗) and its moment must be numbers.
      if (scenario.mass) {
        const Eigen::Vector3d force = -*scenario.mass * scenario.gravity;
        const Eigen::Vector3d moment = (scenario.queries.com_positions.back() - scenario.reference_point).cross(force);
        if (!force.allFinite() || !moment.allFinite()) {
          c.Fail("the required wrench of mass " + Json(*scenario.mass).dump() + " kg here overflows");
        }
      }
    }
    if (!scenario.queries.com_positions.empty()) root.Require("mass", "required by queries.com_positions");
  }
  if (auto region = queries.Find("feasible_region")) {
    if (region->IsBool()) {
      if (region->Bool()) scenario.queries.region_height = scenario.com.z();
    } else {
      region->ExpectObject({"height"});
      scenario.queries.region_height = (*region)["height"].Number();
    }
    if (scenario.queries.region_height) root.Require("mass", "required by queries.feasible_region");
  }
  if (auto optimise = queries.Find("optimise_stance")) {
    scenario.queries.optimise_stance = optimise->Bool();
    if (scenario.queries.optimise_stance) {
      // The optimiser moves the body over feet fixed in the world, placing
      // them by IK at every candidate.
      if (!scenario.robot) optimise->Fail("needs a robot (the feet are placed by inverse kinematics)");
      root.Require("mass", "required by queries.optimise_stance");
      for (std::size_t i = 0; i < scenario.contacts.size(); ++i) {
        if (!scenario.contacts[i].position || scenario.contacts[i].joint_positions) {
          optimise->Fail("needs every contact placed by \"position\"; contacts[" + std::to_string(i) +
                         "] gives joint_positions");
        }
      }
    }
  }
}

}  // namespace

Scenario ParseScenario(const std::string& json_text, const std::string& source, const std::string& directory) {
  const Json document = internal::ParseDocument(json_text, source, "scenario");
  const Node root(document, "", source);
  root.ExpectObject({"robot", "mass", "com", "gravity", "reference_point", "friction", "torque_limits",
                     "include_leg_gravity", "backend", "contacts", "queries"});
  Scenario scenario;
  scenario.source = source;
  // With a robot its legs take the torque limits (ReadRobot); without one a
  // list is every contact's that gives none of its own.
  const std::optional<Node> torque_limits = root.Find("torque_limits");
  if (auto robot = root.Find("robot")) {
    scenario.robot = ReadRobot(*robot, torque_limits, directory, &scenario.robot_json);
  } else if (torque_limits && !torque_limits->IsArray()) {
    torque_limits->Fail(torque_limits->IsObject()
                            ? "per-leg limits need a robot; give torque_min/torque_max per contact"
                            : "must be a list (symmetric limits) or {leg: {\"min\": […], \"max\": […]}}");
  }
  if (auto mass = root.Find("mass")) scenario.mass = mass->Positive();
  if (auto com = root.Find("com")) scenario.com = com->Vector(3);
  if (auto gravity = root.Find("gravity")) scenario.gravity = gravity->Vector(3);
  if (auto o = root.Find("reference_point")) scenario.reference_point = o->Vector(3);
  if (auto leg_gravity = root.Find("include_leg_gravity")) scenario.include_leg_gravity = leg_gravity->Bool();
  if (auto backend = root.Find("backend")) {
    scenario.backend = backend->String();
    const std::vector<std::string> known = KnownBackends();
    if (std::find(known.begin(), known.end(), scenario.backend) == known.end()) {
      std::string names;
      for (const std::string& name : known) names += (names.empty() ? "" : ", ") + name;
      backend->Fail("unknown backend \"" + scenario.backend + "\" (known: " + names + ")");
    }
  }
  FrictionCone defaults;
  if (auto friction = root.Find("friction")) {
    friction->ExpectObject({"mu", "cone_edges", "approximation", "normal", "f_min", "f_max"});
    defaults = ReadFriction(*friction, defaults);
  }

  const std::vector<Node> contacts = root["contacts"].Items();
  if (contacts.empty()) root["contacts"].Fail("must list at least one contact");
  for (const Node& node : contacts) {
    scenario.contacts.push_back(ReadContact(node, scenario, defaults, torque_limits));
  }

  if (auto queries = root.Find("queries")) ReadQueries(*queries, root, scenario);
  return scenario;
}

Scenario LoadScenario(const std::string& path) {
  return ParseScenario(internal::ReadBoundedFile(path, kMaxScenarioBytes, "scenario file"), path,
                       std::filesystem::path(path).parent_path().string());
}

}  // namespace actpoly
