#include "actpoly/scenario/sample_spec.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "actpoly/geometry/internal/validation.h"
#include "eigen_json.h"
#include "json_node.h"
#include "reader_parts.h"

namespace actpoly {
namespace {

using internal::Json;
using internal::JsonList;
using internal::Node;

// A range: a number (a constant) or [min, max] with min <= max.
UniformRange ReadRange(const Node& node) {
  if (node.json().is_number()) {
    const double x = node.Number();
    return {x, x};
  }
  const Eigen::VectorXd r = node.Vector(2);
  if (!(r[0] <= r[1])) node.Fail("must be [min, max] with min <= max");
  return {r[0], r[1]};
}

Eigen::Vector3d ReadBox(const Node& node) {
  const Eigen::Vector3d box = node.Vector(3);
  if ((box.array() < 0.0).any()) node.Fail("half-widths must be >= 0");
  return box;
}

std::uint64_t ReadCount(const Node& node, std::uint64_t maximum) {
  if (!node.json().is_number_unsigned()) node.Fail("must be a non-negative integer, got " + node.json().dump());
  const auto value = node.json().get<std::uint64_t>();
  if (value > maximum) node.Fail("must be at most " + std::to_string(maximum));
  return value;
}

void ReadDistribution(const Node& root, const Robot& robot, StanceDistribution& d) {
  const Node feet = root["feet"];
  if (!feet.IsObject() || feet.json().empty()) feet.Fail("must be an object {leg: [x, y, z]} of nominal feet");
  for (const auto& [leg, position] : feet.json().items()) {
    try {
      (void)robot.leg(leg);
    } catch (const std::invalid_argument& e) {
      feet[leg].Fail(e.what());
    }
    d.nominal_feet.emplace_back(leg, feet[leg].Vector(3));
  }
  if (auto box = root.Find("foot_box")) d.foot_box = ReadBox(*box);
  if (auto com = root.Find("com")) d.com_nominal = com->Vector(3);
  if (auto box = root.Find("com_box")) d.com_box = ReadBox(*box);
  if (auto roll = root.Find("roll")) d.roll = ReadRange(*roll);
  if (auto pitch = root.Find("pitch")) d.pitch = ReadRange(*pitch);
  if (auto mu = root.Find("mu")) {
    d.mu = ReadRange(*mu);
    if (!(d.mu.min > 0.0)) mu->Fail("must be > 0");
  }
  if (auto scale = root.Find("torque_scale")) {
    d.torque_scale = ReadRange(*scale);
    if (!(d.torque_scale.min > 0.0)) scale->Fail("must be > 0");
  }
  if (auto seed = root.Find("seed")) d.seed = ReadCount(*seed, std::numeric_limits<std::uint64_t>::max());
}

Json RangeJson(const UniformRange& r) { return Json::array({r.min, r.max}); }

}  // namespace

SampleSpec ParseSampleSpec(const std::string& json_text, const std::string& source, const std::string& directory) {
  const Json document = internal::ParseDocument(json_text, source, "sampling spec");
  const Node root(document, "", source);
  root.ExpectObject({"robot", "torque_limits", "mass", "gravity", "friction", "include_leg_gravity", "exact_margin",
                     "count", "seed", "feet", "foot_box", "com", "com_box", "roll", "pitch", "mu", "torque_scale"});
  SampleSpec spec;
  spec.source = source;
  spec.robot = internal::ReadRobot(root["robot"], root.Find("torque_limits"), directory, &spec.robot_json);
  if (auto limits = root.Find("torque_limits")) spec.torque_limits_json = limits->json().dump();
  spec.options.mass = root.Find("mass") ? root["mass"].Positive() : spec.robot->mass();
  if (!(spec.options.mass > 0.0)) root.Require("mass", "the robot's description has no mass");
  if (auto gravity = root.Find("gravity")) spec.options.gravity = gravity->Vector(3);
  if (auto friction = root.Find("friction")) {
    friction->ExpectObject({"cone_edges", "approximation", "normal", "f_min", "f_max"});
    spec.options.friction = internal::ReadFriction(*friction, spec.options.friction);
  }
  if (auto leg_gravity = root.Find("include_leg_gravity")) spec.options.include_leg_gravity = leg_gravity->Bool();
  if (auto exact = root.Find("exact_margin")) spec.options.exact_margin = exact->Bool();
  if (auto count = root.Find("count")) spec.count = ReadCount(*count, std::uint64_t{1} << 40);
  ReadDistribution(root, *spec.robot, spec.distribution);
  spec.options.friction.mu = spec.distribution.mu.min;
  spec.options.friction.Validate();
  return spec;
}

SampleSpec LoadSampleSpec(const std::string& path) {
  return ParseSampleSpec(internal::ReadBoundedFile(path, kMaxSampleSpecBytes, "sampling spec"), path,
                         std::filesystem::path(path).parent_path().string());
}

std::string SampleSpecJson(const SampleSpec& spec) {
  const StanceDistribution& d = spec.distribution;
  const FrictionCone& cone = spec.options.friction;
  Json out;
  out["robot"] = Json::parse(spec.robot_json);
  if (!spec.torque_limits_json.empty()) out["torque_limits"] = Json::parse(spec.torque_limits_json);
  out["mass"] = spec.options.mass;
  out["gravity"] = JsonList(spec.options.gravity);
  out["friction"] = {{"cone_edges", cone.edges},
                     {"approximation", std::string(ToString(cone.approximation))},
                     {"normal", JsonList(cone.normal)},
                     {"f_min", cone.f_min}};
  if (std::isfinite(cone.f_max)) out["friction"]["f_max"] = cone.f_max;
  out["include_leg_gravity"] = spec.options.include_leg_gravity;
  out["exact_margin"] = spec.options.exact_margin;
  out["count"] = spec.count;
  out["seed"] = d.seed;
  Json feet = Json::object();
  for (const auto& [leg, p] : d.nominal_feet) feet[leg] = JsonList(p);
  out["feet"] = feet;
  out["foot_box"] = JsonList(d.foot_box);
  out["com"] = JsonList(d.com_nominal);
  out["com_box"] = JsonList(d.com_box);
  out["roll"] = RangeJson(d.roll);
  out["pitch"] = RangeJson(d.pitch);
  out["mu"] = RangeJson(d.mu);
  out["torque_scale"] = RangeJson(d.torque_scale);
  return out.dump(2) + "\n";
}

}  // namespace actpoly
