#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/scenario/trajectory_file.h"
#include "json_node.h"
#include "reader_parts.h"

namespace actpoly {
namespace {

using internal::Json;
using internal::Node;

TrajectorySample ReadSample(const Node& node, const Robot& robot) {
  node.ExpectObject({"t", "com", "com_acceleration", "angular_momentum_rate", "base_position", "base_orientation",
                     "base_velocity", "base_angular_velocity", "feet", "joint_positions"});
  TrajectorySample sample;
  sample.t = node["t"].Number();
  sample.p_WCoM = node["com"].Vector(3);
  if (auto a = node.Find("com_acceleration")) sample.a_WCoM = a->Vector(3);
  if (auto l = node.Find("angular_momentum_rate")) sample.angular_momentum_rate = l->Vector(3);
  if (auto p = node.Find("base_position")) sample.p_WB = p->Vector(3);
  if (auto v = node.Find("base_velocity")) sample.v_WB = v->Vector(3);
  if (auto w = node.Find("base_angular_velocity")) sample.omega_WB = w->Vector(3);
  if (auto R = node.Find("base_orientation")) {
    const Eigen::VectorXd wxyz = R->Vector(4);
    if (!(wxyz.norm() > 0.0)) R->Fail("must be a nonzero quaternion [w, x, y, z]");
    sample.R_WB = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
  }
  const Node feet = node["feet"];
  if (!feet.IsObject()) feet.Fail("must be an object {leg: [x, y, z]} of the feet in contact");
  for (const auto& [leg, position] : feet.json().items()) {
    const Node foot = feet[leg];
    try {
      (void)robot.leg(leg);
    } catch (const std::invalid_argument& e) {
      foot.Fail(e.what());
    }
    sample.feet.emplace_back(leg, foot.Vector(3));
  }
  if (auto given = node.Find("joint_positions")) {
    if (!given->IsObject()) given->Fail("must be an object {leg: [q_1, …]} of feet in `feet`");
    sample.joint_positions.resize(sample.feet.size());
    for (const auto& [leg, angles] : given->json().items()) {
      const Node q = (*given)[leg];
      std::size_t i = 0;
      while (i < sample.feet.size() && sample.feet[i].first != leg) ++i;
      if (i == sample.feet.size()) q.Fail("names no foot of this sample's `feet`");
      sample.joint_positions[i] = q.Vector(robot.leg(leg).num_joints());
    }
  }
  return sample;
}

}  // namespace

TrajectoryFile ParseTrajectory(const std::string& json_text, const std::string& source, const std::string& directory) {
  const Json document = internal::ParseDocument(json_text, source, "trajectory");
  const Node root(document, "", source);
  root.ExpectObject({"robot", "mass", "gravity", "friction", "torque_limits", "include_leg_gravity", "leg_dynamics",
                     "torque_speed", "exact_margin", "samples"});
  TrajectoryFile file;
  file.source = source;
  std::string spec;
  file.robot = internal::ReadRobot(root["robot"], root.Find("torque_limits"), directory, &spec);
  file.options.mass = root.Find("mass") ? root["mass"].Positive() : file.robot->mass();
  if (!(file.options.mass > 0.0)) root.Require("mass", "the robot's description has no mass");
  if (auto gravity = root.Find("gravity")) file.options.gravity = gravity->Vector(3);
  if (auto friction = root.Find("friction")) {
    friction->ExpectObject({"mu", "cone_edges", "approximation", "normal", "f_min", "f_max"});
    file.options.friction = internal::ReadFriction(*friction, file.options.friction);
  }
  if (auto leg_gravity = root.Find("include_leg_gravity")) file.options.include_leg_gravity = leg_gravity->Bool();
  if (auto dynamics = root.Find("leg_dynamics")) file.options.leg_dynamics = dynamics->Bool();
  if (auto exact = root.Find("exact_margin")) file.options.exact_margin = exact->Bool();
  if (auto motor = root.Find("torque_speed")) {
    motor->ExpectObject({"stall_torque", "no_load_speed", "peak_torque"});
    try {
      const TorqueSpeedCurve curve = TorqueSpeedCurve::MotorLine(
          (*motor)["stall_torque"].Number(), (*motor)["no_load_speed"].Number(), (*motor)["peak_torque"].Number());
      for (const auto& leg : file.robot->legs()) {
        file.options.torque_speed[leg->name()].assign(static_cast<std::size_t>(leg->num_joints()), curve);
      }
    } catch (const std::invalid_argument& e) {
      motor->Fail(e.what());
    }
  }
  const std::vector<Node> samples = root["samples"].Items();
  if (samples.empty()) root["samples"].Fail("must list at least one sample");
  for (const Node& node : samples) {
    file.samples.push_back(ReadSample(node, *file.robot));
    if (file.samples.size() > 1 && !(file.samples.back().t > file.samples[file.samples.size() - 2].t)) {
      node["t"].Fail("must be later than the sample before's, got " + node["t"].json().dump());
    }
  }
  return file;
}

bool IsTrajectoryFile(const std::string& path) {
  const Json document =
      Json::parse(internal::ReadBoundedFile(path, kMaxTrajectoryBytes, "trajectory file"), nullptr, false);
  return document.is_object() && document.contains("samples");
}

TrajectoryFile LoadTrajectory(const std::string& path) {
  return ParseTrajectory(internal::ReadBoundedFile(path, kMaxTrajectoryBytes, "trajectory file"), path,
                         std::filesystem::path(path).parent_path().string());
}

}  // namespace actpoly
