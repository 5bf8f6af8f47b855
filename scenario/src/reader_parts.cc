#include "reader_parts.h"

#include <filesystem>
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

std::shared_ptr<const Robot> ReadRobot(const Node& node, const std::optional<Node>& torque_limits,
                                       const std::string& directory, std::string* spec) {
  if (!node.IsObject()) {
    const std::string name = node.String();
    if (name != "hyq") node.Fail("must be \"hyq\" or {\"urdf\": …}, got \"" + name + "\"");
    Eigen::Vector3d tau = HyQDefaultTorqueLimits();
    if (torque_limits && torque_limits->IsArray()) tau = torque_limits->Vector(3);
    if ((tau.array() <= 0.0).any()) torque_limits->Fail("must be positive");
    *spec = Json(name).dump();
    return std::make_shared<const Robot>(MakeHyQ(tau));
  }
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
  return std::make_shared<const Robot>(
      MakeUrdfRobot(UrdfDescription::FromFile(file.string()), node["base"].String(), feet));
}

}  // namespace actpoly::internal
