#include "reader_parts.h"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/scenario/scenario.h"

namespace actpoly::internal {

Json ParseDocument(const std::string& json_text, const std::string& source, const char* what) {
  if (const std::size_t nul = json_text.find('\0'); nul != std::string::npos) {
    throw std::invalid_argument(source + ": not a JSON text: a NUL byte at offset " + std::to_string(nul));
  }
  // Nesting is checked as the parser goes, before its recursion can
  // exhaust the stack.
  const Json::parser_callback_t shallow = [&source, what](int depth, Json::parse_event_t, Json&) {
    if (depth > kMaxScenarioDepth) {
      throw std::invalid_argument(source + ": not a " + what + ": nested deeper than " +
                                  std::to_string(kMaxScenarioDepth) + " levels");
    }
    return true;
  };
  Json document;
  try {
    document = Json::parse(json_text, shallow);
  } catch (const Json::exception& error) {
    // Syntax, and numbers out of the double range ("number overflow").
    throw std::invalid_argument(source + ": not valid JSON: " + error.what());
  }
  return document;
}

FrictionCone ReadFriction(const Node& node, FrictionCone cone) {
  if (auto mu = node.Find("mu")) {
    cone.mu = mu->Positive();
    if (cone.mu > FrictionCone::kMaxMu) {
      mu->Fail("must be ≤ " + Json(FrictionCone::kMaxMu).dump() + ", got " + mu->json().dump());
    }
  }
  if (auto edges = node.Find("cone_edges")) cone.edges = edges->Integer(3, FrictionCone::kMaxEdges);
  if (auto approximation = node.Find("approximation")) {
    const std::string name = approximation->String();
    if (name != "inner" && name != "outer") approximation->Fail("must be \"inner\" or \"outer\", got \"" + name + "\"");
    cone.approximation = ParseConeApproximation(name);
  }
  if (auto normal = node.Find("normal")) {
    cone.normal = normal->Vector(3);
    if (!(cone.normal.norm() > 0.0)) normal->Fail("must not be zero");
  }
  if (auto f_min = node.Find("f_min")) {
    cone.f_min = f_min->Number();
    if (cone.f_min < 0.0) f_min->Fail("must be ≥ 0");
  }
  if (auto f_max = node.Find("f_max")) {
    cone.f_max = f_max->Positive();
    if (cone.f_max < cone.f_min) f_max->Fail("must be ≥ f_min");
  }
  return cone;
}

namespace {

// The torque limits a file gives, per leg of `robot`: a list, ±τ for every
// joint of every leg, or {leg: {"min": […], "max": […]}}.
std::map<std::string, TorqueLimits> ReadTorqueLimits(const Node& node, const Robot& robot) {
  std::map<std::string, TorqueLimits> limits;
  if (node.IsArray()) {
    const int n = robot.legs().front()->num_joints();
    for (const auto& leg : robot.legs()) {
      if (leg->num_joints() != n) {
        node.Fail("a list gives every joint of every leg its limit, but leg '" + leg->name() + "' has " +
                  std::to_string(leg->num_joints()) + " joints and leg '" + robot.legs().front()->name() + "' " +
                  std::to_string(n) + ": give {leg: {\"min\": […], \"max\": […]}}");
      }
    }
    const Eigen::VectorXd tau = node.Vector(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!(tau[j] > 0.0)) {
        node.Fail("must be positive (symmetric limits ±τ), got " + Json(tau[j]).dump() + " at [" + std::to_string(j) +
                  "]");
      }
    }
    for (const auto& leg : robot.legs()) limits[leg->name()] = TorqueLimits{-tau, tau};
    return limits;
  }
  if (!node.IsObject()) node.Fail("must be a list (symmetric limits) or {leg: {\"min\": […], \"max\": […]}}");
  for (const auto& item : node.json().items()) {
    const Node entry = node[item.key()];
    int n = 0;
    try {
      n = robot.leg(item.key()).num_joints();
    } catch (const std::invalid_argument& e) {
      entry.Fail(e.what());
    }
    entry.ExpectObject({"min", "max"});
    TorqueLimits leg{entry["min"].Vector(n), entry["max"].Vector(n)};
    for (int j = 0; j < n; ++j) {
      if (leg.tau_min[j] > leg.tau_max[j]) {
        entry.Fail("min[" + std::to_string(j) + "] = " + Json(leg.tau_min[j]).dump() + " exceeds max[" +
                   std::to_string(j) + "] = " + Json(leg.tau_max[j]).dump());
      }
    }
    limits[item.key()] = std::move(leg);
  }
  return limits;
}

}  // namespace

std::shared_ptr<const Robot> ReadRobot(const Node& node, const std::optional<Node>& torque_limits,
                                       const std::string& directory, std::string* spec) {
  std::shared_ptr<const Robot> robot;
  if (!node.IsObject()) {
    const std::string name = node.String();
    if (name != "hyq") node.Fail("must be \"hyq\" or {\"urdf\": …}, got \"" + name + "\"");
    *spec = Json(name).dump();
    robot = std::make_shared<const Robot>(MakeHyQ(HyQDefaultTorqueLimits()));
  } else {
    node.ExpectObject({"urdf", "base", "feet"});
    const Node feet_node = node["feet"];
    if (!feet_node.IsObject()) feet_node.Fail("must be an object {leg: foot link}");
    std::vector<std::pair<std::string, std::string>> feet;
    for (const auto& [leg, foot] : feet_node.json().items()) feet.emplace_back(leg, feet_node[leg].String());
    std::filesystem::path file = node["urdf"].String();
    if (file.is_relative()) file = std::filesystem::path(directory) / file;
    Json urdf = node.json();
    urdf["urdf"] = std::filesystem::absolute(file).lexically_normal().string();
    *spec = urdf.dump();
    robot = std::make_shared<const Robot>(
        MakeUrdfRobot(UrdfDescription::FromFile(file.string()), node["base"].String(), feet));
  }
  if (!torque_limits) return robot;
  return std::make_shared<const Robot>(WithTorqueLimits(*robot, ReadTorqueLimits(*torque_limits, *robot)));
}

}  // namespace actpoly::internal
