#include "actpoly/scenario/stance_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "actpoly/backends/backend.h"
#include "actpoly/motion/limit_names.h"
#include "actpoly/plot/region_plot.h"
#include "actpoly/wrench/binding_limits.h"
#include "actpoly/wrench/required_wrench.h"
#include "force_mesh.h"

namespace actpoly {
namespace {

constexpr double kPolytopeSize = 0.25;  // m, the largest force set's extent drawn
constexpr double kConeLength = 0.15;    // m

void AddRegions(const Scenario& scenario, const Analysis& analysis, SceneView& scene) {
  const double z = scenario.queries.region_height.value_or(scenario.com.z());
  const std::pair<const char*, const std::optional<Region>*> regions[] = {{"support", &analysis.support_region},
                                                                          {"actuation", &analysis.actuation_region},
                                                                          {"feasible", &analysis.feasible_region}};
  for (const auto& [kind, region] : regions) {
    if (!*region || (*region)->status != Region::Status::kOk) continue;
    const Eigen::Matrix2Xd& xy = (*region)->vertices;
    SceneLine line{"regions", std::string(kind) + " region", Eigen::Matrix3Xd(3, xy.cols()), RegionColour(kind), true};
    line.points.topRows<2>() = xy;
    line.points.row(2).setConstant(z);
    scene.lines.push_back(line);
    if (std::string(kind) != "feasible" || xy.cols() < 3) continue;
    SceneMesh fill{"regions", line.points, {}, {}, RegionColour(kind), 0.25};
    for (int k = 1; k + 1 < xy.cols(); ++k) {
      fill.triangles.push_back({0, k, k + 1});
      fill.labels.push_back("feasible region (CoM at z = " + std::to_string(z) + " m)");
    }
    scene.meshes.push_back(fill);
  }
}

// The label of an FWP facet: the limits that bind on it, per contact.
std::string FacetLimits(const Stance& stance, const Wrench& a) {
  std::string text = "FWP facet:";
  for (const BindingLimits& b : BindingLimitsOnFacet(stance, a)) {
    if (b.torque_limits + b.friction_faces == 0) continue;
    text += " " + b.contact + " (" + std::to_string(b.torque_limits) + " torque, " + std::to_string(b.friction_faces) +
            " friction)";
  }
  return text;
}

// The FWP row a facet of its slice at moment m comes from: the rows whose
// force part points along a, the tightest of them at m.
Eigen::Index SliceRow(const HPolytope& fwp, const Eigen::Vector3d& m, const Eigen::Vector3d& a) {
  Eigen::Index best = 0;
  double best_offset = std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < fwp.num_inequalities(); ++r) {
    const Eigen::Vector3d force = fwp.A().row(r).head<3>().transpose();
    const double length = force.norm();
    if (!(length > 0.0) || force.dot(a) < (1.0 - 1e-9) * length) continue;
    const double offset = (fwp.b()[r] - fwp.A().row(r).tail<3>().dot(m)) / length;
    if (offset < best_offset) best_offset = offset, best = r;
  }
  return best;
}

// The FWP's slice at the required wrench's moment, {f : [f; m_req] ∈ FWP}:
// the net forces the contacts can push while making that moment, drawn at
// the CoM at the force sets' scale, so that the required force's arrow ends
// inside it exactly when the CoM query is feasible.
void AddFwpSlice(const Scenario& scenario, const Analysis& analysis, const Wrench& w, double scale, SceneView& scene) {
  if (!analysis.fwp.h_rep || !analysis.fwp.succeeded()) return;
  const HPolytope& fwp = *analysis.fwp.h_rep;
  const Eigen::Vector3d m = w.tail<3>();
  const HPolytope slice(fwp.A().leftCols<3>(), fwp.b() - fwp.A().rightCols<3>() * m, fwp.C().leftCols<3>(),
                        fwp.d() - fwp.C().rightCols<3>() * m);
  const Conversion forces = MakeBackend(scenario.backend)->ToVRepresentation(slice);
  if (forces.status == ConversionStatus::kEmpty) {
    scene.legend.push_back("FWP slice at the required moment: empty (no contact forces make that moment)");
  }
  if (!internal::Drawable(forces)) return;
  SceneMesh mesh = internal::FacetMesh(forces, scenario.com, scale, [&](const Eigen::Vector3d& a) {
    return FacetLimits(analysis.stance, fwp.A().row(SliceRow(fwp, m, a)).transpose());
  });
  mesh.layer = "FWP slice at the required moment";
  mesh.rgb = {0.55, 0.2, 0.75};
  mesh.opacity = 0.12;
  scene.meshes.push_back(mesh);
}

}  // namespace

SceneView StanceScene(const Scenario& scenario, const Analysis& analysis) {
  const Stance& stance = analysis.stance;
  double extent = 0.0;
  for (const ContactSets& c : stance.contacts()) {
    for (const Conversion* set : {&c.feasible, &c.actuation}) {
      if (internal::Drawable(*set)) extent = std::max(extent, set->v_rep->vertices().cwiseAbs().maxCoeff());
    }
  }
  SceneView scene;
  scene.title = scenario.source;
  const double scale = internal::ForceScale(extent, kPolytopeSize, "set", scene);  // m per N
  scene.points.push_back({"robot", "base origin", Eigen::Vector3d::Zero(), {0.2, 0.2, 0.2}, 0.02});
  for (std::size_t i = 0; i < analysis.contacts.size(); ++i) {
    const ContactSets& c = stance.contacts()[i];
    const std::vector<std::string> joints =
        scenario.robot ? JointNames(scenario.robot->leg(c.name)) : std::vector<std::string>{};
    const Eigen::MatrixXd& J = analysis.contacts[i].jacobian;
    scene.points.push_back({"feet", c.name + " foot", c.p_WC, {0.05, 0.05, 0.05}, 0.015});
    // The leg's links from the base origin, or a line to the foot when only
    // the foot is known (no robot).
    const Eigen::VectorXd& q = analysis.contacts[i].q;
    const Eigen::Matrix3Xd links =
        scenario.robot && q.size() > 0 ? scenario.robot->leg(c.name).LinkPoints(q) : Eigen::Matrix3Xd(c.p_WC);
    SceneLine leg{"robot", c.name + " leg", Eigen::Matrix3Xd(3, links.cols() + 1), {0.45, 0.45, 0.45}, false};
    leg.points << Eigen::Vector3d::Zero(), links;
    scene.lines.push_back(leg);
    SceneLine ring{"friction cones", c.name + " friction pyramid", Eigen::Matrix3Xd(3, c.cone_edges.cols()),
                   RegionColour("support"), true};
    for (Eigen::Index k = 0; k < c.cone_edges.cols(); ++k) {
      const Eigen::Vector3d tip = c.p_WC + kConeLength * c.cone_edges.col(k);
      ring.points.col(k) = tip;
      SceneLine edge{"friction cones", c.name + " friction edge", Eigen::Matrix3Xd(3, 2), RegionColour("support"),
                     false};
      edge.points << c.p_WC, tip;
      scene.lines.push_back(edge);
    }
    scene.lines.push_back(ring);
    const LimitNamer namer(c.name, c.friction, J, joints);
    const auto limit = [&](const Eigen::Vector3d& a) { return namer.Identify(a).name; };
    if (internal::Drawable(c.actuation)) {
      SceneMesh P = internal::FacetMesh(c.actuation, c.p_WC, scale, limit);
      P.layer = "actuation P";
      P.rgb = RegionColour("actuation");
      P.opacity = 0.15;
      scene.meshes.push_back(P);
    }
    if (internal::Drawable(c.feasible)) {
      SceneMesh F = internal::FacetMesh(c.feasible, c.p_WC, scale, limit);
      F.layer = "feasible forces F";
      scene.meshes.push_back(F);
    }
  }
  if (scenario.mass) {
    const Wrench w = RequiredWrench(*scenario.mass, scenario.com, scenario.reference_point, scenario.gravity);
    scene.points.push_back({"CoM", "CoM", scenario.com, {0.8, 0.1, 0.1}, 0.025});
    SceneLine arrow{"CoM", "the force the contacts must produce", Eigen::Matrix3Xd(3, 2), {0.8, 0.1, 0.1}, false};
    arrow.points << scenario.com, scenario.com + scale * w.head<3>();
    scene.lines.push_back(arrow);
    AddFwpSlice(scenario, analysis, w, scale, scene);
  }
  AddRegions(scenario, analysis, scene);
  return scene;
}

}  // namespace actpoly
