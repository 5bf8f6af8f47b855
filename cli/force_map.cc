#include "force_map.h"

#include <cmath>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/motion/force_map.h"
#include "actpoly/plot/heat_map.h"
#include "actpoly/scenario/scenario.h"
#include "output_files.h"

namespace actpoly::cli {
namespace {

HeatMap Map(const ForceMap& map, const Eigen::MatrixXd& values, const std::string& title, const std::string& label,
            const Eigen::Vector3d& foot, const std::string& leg) {
  HeatMap heat;
  heat.title = title;
  heat.value_label = label;
  heat.x = map.x;
  heat.y = map.z;
  heat.values = values;
  heat.marker = Eigen::Vector2d(foot.x(), foot.z());
  heat.marker_label = leg + " (the scenario's)";
  return heat;
}

}  // namespace

int RunForceMap(const ForceMapRequest& request, std::ostream& out) {
  const Scenario scenario = LoadScenario(request.scenario);
  const std::string where = scenario.source + ": ";
  if (!scenario.robot) throw std::invalid_argument(where + "a force map needs a robot (its legs' IK)");
  if (!scenario.mass) throw std::invalid_argument(where + "a force map needs the robot's mass");
  std::vector<FootContact> feet;
  const ScenarioContact* moved = nullptr;
  for (const ScenarioContact& c : scenario.contacts) {
    feet.push_back(FootOf(c));
    if (c.leg == request.leg) moved = &c;
  }
  if (!moved) throw std::invalid_argument(where + "--leg " + request.leg + " is not among the contacts");
  // The leg's foot where the scenario puts it: its position, or where its
  // joint angles do.
  Eigen::Vector3d foot = moved->position.value_or(Eigen::Vector3d::Zero());
  if (moved->joint_positions) {
    const LegModel& leg = scenario.robot->leg(moved->leg);
    LegKinematics kinematics = leg.MakeKinematics();
    leg.Compute(*moved->joint_positions, kinematics);
    foot = kinematics.p_WF;
  }
  StanceCheckOptions options;
  options.mass = *scenario.mass;
  options.gravity = scenario.gravity;  // the legs' own weight under the scenario's gravity too
  options.include_leg_gravity = scenario.include_leg_gravity;
  const Wrench w = RequiredWrench(*scenario.mass, scenario.com, Eigen::Vector3d::Zero(), scenario.gravity);
  const auto dd = MakeBackend("dd");
  const ForceMap map = LegForceMap(*scenario.robot, request.leg, feet, w, moved->friction,
                                   ForceMapGrid{foot, request.half_width, request.cells}, options, *dd);
  OutputFiles files(request.scenario);
  DrawHeatMap(Map(map, map.max_normal_force, request.leg + ": its largest normal force where its foot is",
                  "largest normal force [N]", foot, request.leg),
              files.Add(request.force, "the force map"));
  if (!request.margin.empty()) {
    DrawHeatMap(Map(map, map.margin, "the stance's margin where " + request.leg + "'s foot is", "margin [N]", foot,
                    request.leg),
                files.Add(request.margin, "--margin"));
  }
  files.Commit();
  const Eigen::Index reachable = (map.max_normal_force.array() == map.max_normal_force.array()).count();
  double best = -INFINITY;
  Eigen::Index row = 0, column = 0;
  for (Eigen::Index r = 0; r < map.margin.rows(); ++r) {
    for (Eigen::Index c = 0; c < map.margin.cols(); ++c) {
      if (map.max_normal_force(r, c) > best) best = map.max_normal_force(r, c), row = r, column = c;
    }
  }
  out << request.leg << ": " << reachable << " of " << map.margin.size() << " foot positions reachable";
  if (reachable > 0) {
    out << "; the largest normal force, " << best << " N, at x = " << map.x[column] << ", z = " << map.z[row] << " m";
  }
  out << "\n";
  return 0;
}

}  // namespace actpoly::cli
