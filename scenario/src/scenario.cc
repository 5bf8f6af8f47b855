#include "actpoly/scenario/scenario.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/internal/validation.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/actuation_polytope.h"

namespace actpoly {
namespace {

using Json = nlohmann::ordered_json;  // keeps the file's order (of the feet, say)

// A JSON value with its path in the document, for messages that name both.
class Node {
 public:
  Node(const Json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::invalid_argument(*source_ + ": " + (path_.empty() ? "the document" : path_) + ": " + what);
  }

  bool Has(const std::string& key) const { return value_->contains(key); }

  Node operator[](const std::string& key) const {
    Require(key);
    return Node(value_->at(key), Join(key), *source_);
  }

  // Fails when `key` is missing, saying why it is required.
  void Require(const std::string& key, const std::string& why = "required") const {
    if (!Has(key)) Node(*value_, Join(key), *source_).Fail("missing (" + why + ")");
  }

  std::optional<Node> Find(const char* key) const {
    if (!Has(key)) return std::nullopt;
    return Node(value_->at(key), Join(key), *source_);
  }

  // An object with no keys outside `known`.
  void ExpectObject(std::initializer_list<const char*> known) const {
    if (!value_->is_object()) Fail("must be an object");
    for (const auto& [key, value] : value_->items()) {
      bool listed = false;
      for (const char* k : known) listed = listed || key == k;
      if (!listed) {
        std::string names;
        for (const char* k : known) names += (names.empty() ? "" : ", ") + std::string(k);
        Node(value, Join(key), *source_).Fail("unknown key (known here: " + names + ")");
      }
    }
  }

  bool IsObject() const { return value_->is_object(); }
  bool IsBool() const { return value_->is_boolean(); }
  bool IsArray() const { return value_->is_array(); }

  double Number() const {
    if (!value_->is_number()) Fail("must be a number, got " + value_->dump());
    const double x = value_->get<double>();
    if (!std::isfinite(x)) Fail("must be finite");
    return x;
  }
  double Positive() const {
    const double x = Number();
    if (!(x > 0.0)) Fail("must be > 0, got " + value_->dump());
    return x;
  }
  // An integer in [minimum, maximum], compared before any narrowing.
  int Integer(int minimum, int maximum) const {
    if (!value_->is_number_integer()) Fail("must be an integer, got " + value_->dump());
    // Compared as a signed 64-bit integer, unless above its range.
    const bool huge =
        value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX);
    const bool in_range = !huge && value_->get<std::int64_t>() >= minimum && value_->get<std::int64_t>() <= maximum;
    if (!in_range) {
      Fail("must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " + value_->dump());
    }
    return value_->get<int>();
  }
  bool Bool() const {
    if (!value_->is_boolean()) Fail("must be true or false, got " + value_->dump());
    return value_->get<bool>();
  }
  std::string String() const {
    if (!value_->is_string()) Fail("must be a string, got " + value_->dump());
    return value_->get<std::string>();
  }

  std::vector<Node> Items() const {
    if (!value_->is_array()) Fail("must be a list");
    std::vector<Node> items;
    for (std::size_t i = 0; i < value_->size(); ++i) {
      items.emplace_back((*value_)[i], path_ + "[" + std::to_string(i) + "]", *source_);
    }
    return items;
  }

  // A list of `size` finite numbers (any length ≥ 1 when size < 0).
  Eigen::VectorXd Vector(int size = -1) const {
    const std::vector<Node> items = Items();
    if (size >= 0 && static_cast<int>(items.size()) != size) {
      Fail("must have " + std::to_string(size) + " entries, got " + std::to_string(items.size()));
    }
    if (items.empty()) Fail("must not be empty");
    Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
    for (std::size_t i = 0; i < items.size(); ++i) v[static_cast<Eigen::Index>(i)] = items[i].Number();
    return v;
  }

  // A list of `rows` rows of equal length.
  Eigen::MatrixXd Matrix(int rows) const {
    const std::vector<Node> items = Items();
    if (static_cast<int>(items.size()) != rows) {
      Fail("must have " + std::to_string(rows) + " rows, got " + std::to_string(items.size()));
    }
    const Eigen::VectorXd first = items[0].Vector();
    Eigen::MatrixXd M(rows, first.size());
    for (int r = 0; r < rows; ++r) M.row(r) = items[r].Vector(static_cast<int>(first.size())).transpose();
    return M;
  }

  const std::string& path() const { return path_; }
  const Json& json() const { return *value_; }

 private:
  std::string Join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const Json* value_;
  std::string path_;
  const std::string* source_;
};

// The friction keys of the scenario's "friction" object or of a contact,
// over `cone` (the defaults).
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

// The robot, and in *spec its JSON for ScenarioJson.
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

}  // namespace

Scenario ParseScenario(const std::string& json_text, const std::string& source, const std::string& directory) {
  if (const std::size_t nul = json_text.find('\0'); nul != std::string::npos) {
    throw std::invalid_argument(source + ": not a JSON text: a NUL byte at offset " + std::to_string(nul));
  }
  // Nesting is checked as the parser goes, before its recursion can
  // exhaust the stack.
  const Json::parser_callback_t shallow = [&source](int depth, Json::parse_event_t, Json&) {
    if (depth > kMaxScenarioDepth) {
      throw std::invalid_argument(source + ": not a scenario: nested deeper than " + std::to_string(kMaxScenarioDepth) +
                                  " levels");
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
  const Node root(document, "", source);
  root.ExpectObject({"robot", "mass", "com", "gravity", "reference_point", "friction", "torque_limits",
                     "include_leg_gravity", "backend", "contacts", "queries"});
  Scenario scenario;
  scenario.source = source;
  const std::optional<Node> torque_limits = root.Find("torque_limits");
  if (torque_limits && !torque_limits->IsArray() && !torque_limits->IsObject()) {
    torque_limits->Fail("must be a list (symmetric limits) or {leg: {\"min\": […], \"max\": […]}}");
  }
  if (auto robot = root.Find("robot")) {
    scenario.robot = ReadRobot(*robot, torque_limits, directory, &scenario.robot_json);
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
    node.ExpectObject({"leg", "position", "joint_positions", "normal", "mu", "cone_edges", "approximation", "f_min",
                       "f_max", "jacobian", "torque_min", "torque_max", "gravity_torques"});
    ScenarioContact contact;
    contact.leg = node["leg"].String();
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
    scenario.contacts.push_back(std::move(contact));
  }
  // Per-leg torque limits {"LF": {"min": […], "max": […]}} for a robot.
  if (torque_limits && torque_limits->IsObject()) {
    if (!scenario.robot) torque_limits->Fail("per-leg limits need a robot; give torque_min/torque_max per contact");
    for (const auto& item : torque_limits->json().items()) {
      const std::string& leg = item.key();
      const Node entry = (*torque_limits)[leg];
      entry.ExpectObject({"min", "max"});
      bool used = false;
      for (ScenarioContact& contact : scenario.contacts) {
        if (contact.leg != leg) continue;
        contact.torque_min = entry["min"].Vector();
        contact.torque_max = entry["max"].Vector();
        if (contact.torque_min->size() != contact.torque_max->size()) entry.Fail("min and max differ in length");
        for (Eigen::Index j = 0; j < contact.torque_min->size(); ++j) {
          if ((*contact.torque_min)[j] > (*contact.torque_max)[j]) {
            entry.Fail("min[" + std::to_string(j) + "] = " + Json((*contact.torque_min)[j]).dump() + " exceeds max[" +
                       std::to_string(j) + "] = " + Json((*contact.torque_max)[j]).dump());
          }
        }
        used = true;
      }
      if (!used) entry.Fail("no contact uses leg '" + leg + "'");
    }
  } else if (torque_limits && scenario.robot && scenario.robot->name() != "hyq") {
    const Eigen::VectorXd tau = torque_limits->Vector();
    for (ScenarioContact& contact : scenario.contacts) {
      contact.torque_max = tau;
      contact.torque_min = -tau;
    }
  }

  if (auto queries = root.Find("queries")) {
    queries->ExpectObject({"wrenches", "com_positions", "feasible_region", "optimise_stance"});
    if (auto wrenches = queries->Find("wrenches")) {
      for (const Node& w : wrenches->Items()) scenario.queries.wrenches.push_back(w.Vector(6));
    }
    if (auto coms = queries->Find("com_positions")) {
      for (const Node& c : coms->Items()) {
        scenario.queries.com_positions.push_back(c.Vector(3));
        // The required wrench m(a − g⃗) and its moment must be numbers.
        if (scenario.mass) {
          const Eigen::Vector3d force = -*scenario.mass * scenario.gravity;
          const Eigen::Vector3d moment =
              (scenario.queries.com_positions.back() - scenario.reference_point).cross(force);
          if (!force.allFinite() || !moment.allFinite()) {
            c.Fail("the required wrench of mass " + Json(*scenario.mass).dump() + " kg here overflows");
          }
        }
      }
      if (!scenario.queries.com_positions.empty()) root.Require("mass", "required by queries.com_positions");
    }
    if (auto region = queries->Find("feasible_region")) {
      if (region->IsBool()) {
        if (region->Bool()) scenario.queries.region_height = scenario.com.z();
      } else {
        region->ExpectObject({"height"});
        scenario.queries.region_height = (*region)["height"].Number();
      }
      if (scenario.queries.region_height) root.Require("mass", "required by queries.feasible_region");
    }
    if (auto optimise = queries->Find("optimise_stance")) {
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
  return scenario;
}

namespace {

Json ToJson(const Eigen::Ref<const Eigen::MatrixXd>& M, bool as_rows) {
  if (!as_rows) return Json(std::vector<double>(M.data(), M.data() + M.size()));
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const Eigen::RowVectorXd row = M.row(i);
    rows.push_back(std::vector<double>(row.data(), row.data() + row.size()));
  }
  return rows;
}

Json Vector(const Eigen::Ref<const Eigen::VectorXd>& v) { return ToJson(v, false); }

}  // namespace

std::string ScenarioJson(const Scenario& scenario) {
  Json out;
  if (scenario.robot) out["robot"] = Json::parse(scenario.robot_json);
  if (scenario.mass) out["mass"] = *scenario.mass;
  out["com"] = Vector(scenario.com);
  out["gravity"] = Vector(scenario.gravity);
  out["reference_point"] = Vector(scenario.reference_point);
  out["include_leg_gravity"] = scenario.include_leg_gravity;
  out["backend"] = scenario.backend;
  Json contacts = Json::array();
  for (const ScenarioContact& c : scenario.contacts) {
    Json contact{{"leg", c.leg}};
    if (c.position) contact["position"] = Vector(*c.position);
    if (c.joint_positions) contact["joint_positions"] = Vector(*c.joint_positions);
    if (c.jacobian) contact["jacobian"] = ToJson(*c.jacobian, true);
    if (c.gravity_torques) contact["gravity_torques"] = Vector(*c.gravity_torques);
    Eigen::VectorXd tau_min, tau_max;
    if (scenario.robot) {
      const LegModel& leg = scenario.robot->leg(c.leg);
      tau_min = c.torque_min.value_or(leg.tau_min());
      tau_max = c.torque_max.value_or(leg.tau_max());
    } else {
      tau_min = *c.torque_min;
      tau_max = *c.torque_max;
    }
    contact["torque_min"] = Vector(tau_min);
    contact["torque_max"] = Vector(tau_max);
    contact["normal"] = Vector(c.friction.normal);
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
  for (const Wrench& w : scenario.queries.wrenches) wrenches.push_back(Vector(w));
  for (const Eigen::Vector3d& com : scenario.queries.com_positions) coms.push_back(Vector(com));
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

Scenario LoadScenario(const std::string& path) {
  return ParseScenario(internal::ReadBoundedFile(path, kMaxScenarioBytes, "scenario file"), path,
                       std::filesystem::path(path).parent_path().string());
}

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
      contact = MakeLegContact(scenario.robot->leg(c.leg), FootOf(c), c.friction, scenario.include_leg_gravity, &why);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(where + error.what());
    }
    if (!contact) throw std::invalid_argument(where + why);
    resolved.push_back(ResolvedContact{std::move(contact->contact), std::move(contact->q), contact->kinematics.J_WF});
  }
  return resolved;
}

}  // namespace actpoly
