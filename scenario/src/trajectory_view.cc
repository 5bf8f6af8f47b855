#include "actpoly/scenario/trajectory_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "actpoly/backends/backend.h"
#include "actpoly/motion/limit_names.h"
#include "actpoly/motion/support_phases.h"
#include "actpoly/plot/region_plot.h"
#include "actpoly/scenario/analysis.h"
#include "actpoly/scenario/stance_view.h"
#include "actpoly/wrench/robot_stance.h"
#include "force_mesh.h"

namespace actpoly {
namespace {

constexpr double kForceSetSize = 0.25;  // m, the largest force set F drawn
constexpr std::array<double, 3> kFeasible = {0.05, 0.6, 0.15}, kInfeasible = {0.85, 0.1, 0.1};

std::string Caption(const SampleVerdict& s) {
  char head[64];
  std::snprintf(head, sizeof head, "t = %.3g s: ", s.t);
  std::string text = head;
  if (s.feasible) {
    char margin[64];
    std::snprintf(margin, sizeof margin, "feasible, margin %.3g N", s.margin);
    return text + margin + (s.binding.empty() ? "" : " (least: " + s.binding + ")");
  }
  if (std::isfinite(s.margin)) {
    char margin[64];
    std::snprintf(margin, sizeof margin, "infeasible, margin %.3g N: ", s.margin);
    return text + margin + s.reason;
  }
  return text + "infeasible: " + s.reason;
}

// The support phases' feasible regions, as closed lines at their CoM height.
void AddRegions(const TrajectoryFile& file, const TrajectoryVerdict& verdict, SceneView& scene) {
  for (const SupportPhase& phase : SupportPhases(*file.robot, file.samples, verdict, file.options)) {
    if (phase.feasible.status != Region::Status::kOk) continue;
    const double z = file.samples[(phase.first + phase.last) / 2].p_WCoM.z();
    SceneLine line{"regions", "feasible region of a support phase", Eigen::Matrix3Xd(3, phase.feasible.vertices.cols()),
                   RegionColour("feasible"), true};
    line.points.topRows<2>() = phase.feasible.vertices;
    line.points.row(2).setConstant(z);
    scene.lines.push_back(line);
  }
}

// Each sample's stance at its joint angles (static: without the legs'
// dynamics), for its force sets F; none where it was not set up.
std::vector<std::optional<Stance>> SampleStances(const TrajectoryFile& file, const TrajectoryVerdict& verdict,
                                                 const ConversionBackend& dd) {
  std::vector<std::optional<Stance>> stances(file.samples.size());
  for (std::size_t k = 0; k < file.samples.size(); ++k) {
    const TrajectorySample& sample = file.samples[k];
    const SampleVerdict& s = verdict.samples[k];
    if (sample.feet.empty() || s.q.size() != sample.feet.size()) continue;
    const Eigen::Matrix3d Rt = sample.R_WB.normalized().toRotationMatrix().transpose();
    FrictionCone cone = file.options.friction;
    cone.normal = Rt * file.options.friction.normal;
    std::vector<FootContact> feet;
    for (std::size_t i = 0; i < sample.feet.size(); ++i) {
      feet.push_back(FootContact::AtJointAngles(sample.feet[i].first, s.q[i]));
    }
    stances[k].emplace(
        Contacts(MakeRobotContacts(*file.robot, feet, cone,
                                   LegGravity(file.options.include_leg_gravity, Rt * file.options.gravity))),
        Eigen::Vector3d::Zero(), dd);
  }
  return stances;
}

}  // namespace

SceneView TrajectoryScene(const TrajectoryFile& file, const TrajectoryVerdict& verdict) {
  const auto dd = MakeBackend("dd");
  const std::vector<std::optional<Stance>> stances = SampleStances(file, verdict, *dd);
  double extent = 0.0;
  for (const std::optional<Stance>& stance : stances) {
    if (!stance) continue;
    for (const ContactSets& c : stance->contacts()) {
      if (internal::Drawable(c.feasible)) extent = std::max(extent, c.feasible.v_rep->vertices().cwiseAbs().maxCoeff());
    }
  }
  SceneView scene;
  scene.title = file.source;
  const double scale = internal::ForceScale(extent, kForceSetSize, "set F", scene);  // m per N
  scene.legend.push_back("CoM green where feasible, red where not");
  SceneLine path{"CoM path",
                 "the CoM path",
                 Eigen::Matrix3Xd(3, static_cast<Eigen::Index>(file.samples.size())),
                 {0.3, 0.3, 0.3},
                 false};
  std::vector<Eigen::Vector3d> placed;
  for (std::size_t k = 0; k < file.samples.size(); ++k) {
    const TrajectorySample& sample = file.samples[k];
    path.points.col(static_cast<Eigen::Index>(k)) = sample.p_WCoM;
    for (const auto& [leg, p] : sample.feet) {
      if (std::find(placed.begin(), placed.end(), p) != placed.end()) continue;
      placed.push_back(p);
      scene.points.push_back({"feet", leg + " foot placement", p, {0.05, 0.05, 0.05}, 0.012});
    }
    const SampleVerdict& s = verdict.samples[k];
    SceneFrame& frame = scene.frames.emplace_back();
    frame.t = sample.t;
    frame.feasible = s.feasible;
    frame.margin = s.margin;
    frame.caption = Caption(s);
    const Eigen::Matrix3d R = sample.R_WB.normalized().toRotationMatrix();
    frame.points.push_back({"robot", s.feasible ? "base" : "base (infeasible)", sample.p_WB,
                            s.feasible ? std::array<double, 3>{0.2, 0.2, 0.2} : kInfeasible, 0.02});
    for (std::size_t i = 0; i < sample.feet.size(); ++i) {
      const auto& [leg, p] = sample.feet[i];
      // The leg's links at the sample's joint angles, from the base; a line
      // to the foot where the sample was not set up.
      const Eigen::Matrix3Xd links = i < s.q.size() ? file.robot->leg(leg).LinkPoints(s.q[i]) : Eigen::Matrix3Xd();
      SceneLine line{"robot",
                     leg + " leg",
                     Eigen::Matrix3Xd(3, links.cols() > 0 ? links.cols() + 1 : 2),
                     {0.45, 0.45, 0.45},
                     false};
      line.points.col(0) = sample.p_WB;
      if (links.cols() > 0) {
        line.points.rightCols(links.cols()) = (R * links).colwise() + sample.p_WB;
      } else {
        line.points.col(1) = p;
      }
      frame.lines.push_back(line);
      if (stances[k] && internal::Drawable(stances[k]->contacts()[i].feasible)) {
        const ContactSets& c = stances[k]->contacts()[i];
        const LegModel& model = file.robot->leg(leg);
        LegKinematics kinematics = model.MakeKinematics();
        model.Compute(s.q[i], kinematics);
        const LimitNamer namer(c.name, c.friction, kinematics.J_WF, JointNames(model));
        SceneMesh F = internal::FacetMesh(c.feasible, Eigen::Vector3d::Zero(), scale,
                                          [&](const Eigen::Vector3d& a) { return namer.Identify(a).name; });
        F.vertices = (R * F.vertices).colwise() + p;  // at the foot, in the world
        F.layer = "feasible forces F";
        frame.meshes.push_back(F);
      }
      if (i >= s.forces.size()) continue;
      SceneLine force{"contact forces", leg + " contact force", Eigen::Matrix3Xd(3, 2), {0.1, 0.3, 0.8}, false};
      force.points << p, p + scale * (R * s.forces[i]);
      frame.lines.push_back(force);
    }
    frame.points.push_back({"CoM", s.feasible ? "CoM (feasible)" : "CoM (infeasible)", sample.p_WCoM,
                            s.feasible ? kFeasible : kInfeasible, 0.03});
  }
  scene.lines.push_back(path);
  AddRegions(file, verdict, scene);
  return scene;
}

SceneView FileScene(const std::string& path) {
  if (IsTrajectoryFile(path)) {
    const TrajectoryFile file = LoadTrajectory(path);
    return TrajectoryScene(file, CheckTrajectory(*file.robot, file.samples, file.options));
  }
  const Scenario scenario = LoadScenario(path);
  return StanceScene(scenario, Analyze(scenario));
}

}  // namespace actpoly
