// CoM regions and the stance optimiser.

#include "bindings.h"

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/feasible_region.h"
#include "actpoly/wrench/stance_optimiser.h"

namespace actpoly::python {
namespace {

std::string RegionStatus(Region::Status status) {
  switch (status) {
    case Region::Status::kOk:
      return "ok";
    case Region::Status::kEmpty:
      return "empty";
    case Region::Status::kUnbounded:
      return "unbounded";
    case Region::Status::kFailed:
      return "failed";
  }
  return "failed";
}

py::dict RegionDict(const Region& r) {
  return py::dict("status"_a = RegionStatus(r.status), "vertices"_a = Eigen::MatrixXd(r.vertices), "area"_a = r.area,
                  "message"_a = r.message);
}

ContactLimits ParseLimits(const std::string& name) {
  if (name == "friction_and_actuation") return ContactLimits::kFrictionAndActuation;
  if (name == "friction") return ContactLimits::kFrictionOnly;
  if (name == "actuation") return ContactLimits::kActuationOnly;
  throw std::invalid_argument("limits \"" + name + "\": expected \"friction_and_actuation\", \"friction\" or \"actuation\"");
}

StandingRobot MakeStanding(const Robot& robot, const std::vector<std::pair<std::string, Eigen::Vector3d>>& feet,
                           double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& p_WO,
                           const Eigen::Vector3d& gravity, const FrictionCone& friction, bool include_leg_gravity) {
  StandingRobot standing{robot, {}, friction, include_leg_gravity, mass, com, p_WO, gravity};
  for (const auto& [leg, p] : feet) standing.feet.emplace_back(leg, p);
  return standing;
}

}  // namespace

void BindRegions(py::module_& m) {
  m.def(
      "region",
      [](const HPolytope& wrench_set, const Eigen::Vector3d& p_WO, double mass, double height,
         const Eigen::Vector3d& gravity, const std::string& backend) {
        return RegionDict(RegionByPreimage(wrench_set, p_WO, {mass, height, gravity}, *MakeBackend(backend)));
      },
      "wrench_set"_a, "reference_point"_a, "mass"_a, "height"_a = 0.0, "gravity"_a = kDefaultGravity,
      "backend"_a = "dd", "the CoM (x, y) region at `height` whose static wrench lies in `wrench_set` (FWP, CWC, AWP)");
  m.def(
      "region_from_stance",
      [](const Stance& stance, const std::string& limits, double mass, double height, const Eigen::Vector3d& gravity,
         const std::string& backend) {
        return RegionDict(
            RegionByPreimage(stance, ParseLimits(limits), {mass, height, gravity}, *MakeBackend(backend)));
      },
      "stance"_a, "limits"_a = "friction_and_actuation", "mass"_a, "height"_a = 0.0, "gravity"_a = kDefaultGravity,
      "backend"_a = "dd",
      "the same region as `region` from the stance: the preimage of only the FWP's (or AWP's) facets that the CoM "
      "plane crosses, walked around it; limits as for region_by_projection");
  m.def(
      "region_by_projection",
      [](const Stance& stance, const std::string& limits, double mass, double height, const Eigen::Vector3d& gravity) {
        return RegionDict(RegionByProjection(stance, ParseLimits(limits), {mass, height, gravity}));
      },
      "stance"_a, "limits"_a = "friction_and_actuation", "mass"_a, "height"_a = 0.0, "gravity"_a = kDefaultGravity,
      "the same region by Bretl-Lall projection of the lifted LP (no H-rep); limits \"friction_and_actuation\" "
      "(feasible), \"friction\" (support) or \"actuation\"");

  // The stance optimiser: feet fixed in the world, the body (CoM and reference point) free to move.
  m.def(
      "static_margin",
      [](const Robot& robot, const std::vector<std::pair<std::string, Eigen::Vector3d>>& feet, double mass,
         const Eigen::Vector3d& com, const Eigen::Vector3d& shift, const Eigen::Vector3d& p_WO,
         const Eigen::Vector3d& gravity, const FrictionCone& friction, bool include_leg_gravity,
         double characteristic_length, const std::string& backend) {
        return StaticMargin(MakeStanding(robot, feet, mass, com, p_WO, gravity, friction, include_leg_gravity), shift,
                            *MakeBackend(backend), characteristic_length);
      },
      "robot"_a, "feet"_a, "mass"_a, "com"_a, "shift"_a = Eigen::Vector3d::Zero(),
      "reference_point"_a = Eigen::Vector3d::Zero(), "gravity"_a = kDefaultGravity, "friction"_a = FrictionCone{},
      "include_leg_gravity"_a = true, "characteristic_length"_a = kDefaultCharacteristicLength, "backend"_a = "dd",
      "the static margin with the body moved by `shift` over the fixed feet (-inf when a foot is out of reach)");
  m.def(
      "optimise_stance",
      [](const Robot& robot, const std::vector<std::pair<std::string, Eigen::Vector3d>>& feet, double mass,
         const Eigen::Vector3d& com, const Eigen::Vector3d& p_WO, const Eigen::Vector3d& gravity,
         const FrictionCone& friction, bool include_leg_gravity, bool optimise_height, double search_radius,
         int max_evaluations, double tolerance, double characteristic_length, const std::string& backend) {
        StanceOptimiserOptions options;
        options.optimise_height = optimise_height;
        options.search_radius = search_radius;
        options.max_evaluations = max_evaluations;
        options.tolerance = tolerance;
        options.characteristic_length = characteristic_length;
        const StanceOptimum o =
            OptimiseStance(MakeStanding(robot, feet, mass, com, p_WO, gravity, friction, include_leg_gravity),
                           *MakeBackend(backend), options);
        return py::dict("com"_a = o.p_WCoM, "margin"_a = o.margin, "initial_margin"_a = o.initial_margin,
                        "margin_gain"_a = o.margin_gain(), "joint_positions"_a = o.q, "evaluations"_a = o.evaluations,
                        "rejected"_a = o.rejected, "nlopt_status"_a = o.nlopt_status, "converged"_a = o.converged);
      },
      "robot"_a, "feet"_a, "mass"_a, "com"_a, "reference_point"_a = Eigen::Vector3d::Zero(),
      "gravity"_a = kDefaultGravity, "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true,
      "optimise_height"_a = false, "search_radius"_a = 0.25, "max_evaluations"_a = 300, "tolerance"_a = 1e-4,
      "characteristic_length"_a = kDefaultCharacteristicLength, "backend"_a = "dd",
      "the CoM that maximises the static margin with the feet fixed (NLopt COBYLA); a dict");
}

}  // namespace actpoly::python
