// CoM regions and the stance optimiser.

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/feasible_region.h"
#include "actpoly/wrench/stance_optimiser.h"
#include "bindings.h"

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

ContactLimits ParseLimits(const std::string& name) {
  if (name == "friction_and_actuation") return ContactLimits::kFrictionAndActuation;
  if (name == "friction") return ContactLimits::kFrictionOnly;
  if (name == "actuation") return ContactLimits::kActuationOnly;
  throw std::invalid_argument("limits \"" + name +
                              "\": expected \"friction_and_actuation\", \"friction\" or \"actuation\"");
}

StandingRobot MakeStanding(const Robot& robot, const py::object& feet, double mass, const Eigen::Vector3d& com,
                           const Eigen::Vector3d& p_WO, const Eigen::Vector3d& gravity, const FrictionCone& friction,
                           bool include_leg_gravity) {
  StandingRobot standing{robot, {}, friction, include_leg_gravity, mass, com, p_WO, gravity};
  for (const auto& [leg, p] : FeetArgument(feet)) standing.feet.emplace_back(leg, p);
  return standing;
}

constexpr const char* kRegionParameters = R"doc({mass}
height : float, default 0
    z of the plane the CoM moves in (world frame), m.
{gravity})doc";

constexpr const char* kLimitsParameter = R"doc(limits : str, default "friction_and_actuation"
    Which region: "friction_and_actuation" (feasible), "friction" (support)
    or "actuation".)doc";

std::string RegionDoc(const std::string& summary, const std::string& parameters) {
  return Doc(summary + "\n\nParameters\n----------\n" + parameters + R"doc(

Returns
-------
Region
    status, vertices (2, n) counter-clockwise, area (m^2), message.
)doc");
}

void BindRegionClass(py::module_& m) {
  py::class_<Region>(m, "Region", R"doc(A region of CoM positions (x, y) at a height.

Returned by `region`, `region_from_stance` and `region_by_projection`. In a
notebook it draws itself (SVG).
)doc")
      .def_property_readonly(
          "status", [](const Region& r) { return RegionStatus(r.status); },
          "str: \"ok\", \"empty\", \"unbounded\" or \"failed\"")
      .def_property_readonly(
          "vertices", [](const Region& r) { return Eigen::MatrixXd(r.vertices); },
          "(2, n) array: the polygon's vertices, counter-clockwise, m")
      .def_readonly("area", &Region::area, "float: m^2")
      .def_readonly("message", &Region::message, "str: why, when the status is not \"ok\"")
      .def("__repr__", [](const Region& r) {
        return "Region(status='" + RegionStatus(r.status) + "', vertices=<2x" + std::to_string(r.vertices.cols()) +
               ">, area=" + std::string(py::repr(py::float_(r.area))) +
               (r.message.empty() ? std::string() : ", message='" + r.message + "'") + ")";
      });
}

void BindRegionRoutes(py::module_& m) {
  m.def(
      "region",
      [](const HPolytope& wrench_set, double mass, const Eigen::Vector3d& p_WO, double height,
         const Eigen::Vector3d& gravity, const std::string& backend) {
        return RegionByPreimage(wrench_set, p_WO, {mass, height, gravity}, *MakeBackend(backend));
      },
      "wrench_set"_a, "mass"_a, "reference_point"_a = Eigen::Vector3d::Zero(), "height"_a = 0.0,
      "gravity"_a = kDefaultGravity, "backend"_a = "dd",
      RegionDoc("The CoM positions whose static wrench lies in a wrench set (FWP, CWC or AWP): its preimage.",
                std::string("wrench_set : HPolytope\n    The set, about reference_point.\n") + kRegionParameters +
                    "\n{reference_point}\n{backend}")
          .c_str());
  m.def(
      "region_from_stance",
      [](const Stance& stance, double mass, const std::string& limits, double height, const Eigen::Vector3d& gravity,
         const std::string& backend) {
        return RegionByPreimage(stance, ParseLimits(limits), {mass, height, gravity}, *MakeBackend(backend));
      },
      "stance"_a, "mass"_a, "limits"_a = "friction_and_actuation", "height"_a = 0.0, "gravity"_a = kDefaultGravity,
      "backend"_a = "dd",
      RegionDoc("The same region as `region`, fast, from the stance: only the FWP's (or AWP's) facets that the CoM "
                "plane crosses, walked around it.",
                std::string("{stance}\n") + kRegionParameters + "\n" + kLimitsParameter + "\n{backend}")
          .c_str());
  m.def(
      "region_by_projection",
      [](const Stance& stance, double mass, const std::string& limits, double height, const Eigen::Vector3d& gravity) {
        return RegionByProjection(stance, ParseLimits(limits), {mass, height, gravity});
      },
      "stance"_a, "mass"_a, "limits"_a = "friction_and_actuation", "height"_a = 0.0, "gravity"_a = kDefaultGravity,
      RegionDoc("The same region by Bretl-Lall iterative projection of the lifted LP (no H-rep).",
                std::string("{stance}\n") + kRegionParameters + "\n" + kLimitsParameter)
          .c_str());
}

constexpr const char* kStandingParameters = R"doc({robot}
{feet}
{mass}
com : (3,) array
    The CoM at the start (world frame), m.)doc";

constexpr const char* kStandingOptions = R"doc({reference_point}
{gravity}
{friction}
{include_leg_gravity})doc";

void BindOptimiser(py::module_& m) {
  py::class_<StanceOptimum>(m, "StanceOptimum", "The stance optimiser's answer: the best CoM and its margin.")
      .def_readonly("com", &StanceOptimum::p_WCoM, "(3,) array: the best CoM found, m")
      .def_readonly("margin", &StanceOptimum::margin, "float: its static margin, N")
      .def_readonly("initial_margin", &StanceOptimum::initial_margin, "float: the starting CoM's margin, N")
      .def_property_readonly("margin_gain", &StanceOptimum::margin_gain, "float: margin - initial_margin, N")
      .def_readonly("joint_positions", &StanceOptimum::q, "list of (n,) arrays: the joint angles there, per foot")
      .def_readonly("evaluations", &StanceOptimum::evaluations, "int: objective evaluations")
      .def_readonly("rejected", &StanceOptimum::rejected, "int: evaluations with a foot out of reach or no FWP")
      .def_readonly("nlopt_status", &StanceOptimum::nlopt_status, "str: NLopt's result, e.g. \"XTOL_REACHED\"")
      .def_readonly("converged", &StanceOptimum::converged, "bool: NLopt reported success")
      .def("__repr__", [](const StanceOptimum& o) {
        return "StanceOptimum(com=" + std::string(py::repr(py::cast(o.p_WCoM).attr("tolist")())) +
               ", margin=" + std::string(py::repr(py::float_(o.margin))) +
               ", margin_gain=" + std::string(py::repr(py::float_(o.margin_gain()))) +
               ", converged=" + (o.converged ? "True" : "False") + ")";
      });
  m.def(
      "static_margin",
      [](const Robot& robot, const py::object& feet, double mass, const Eigen::Vector3d& com,
         const Eigen::Vector3d& shift, const Eigen::Vector3d& p_WO, const Eigen::Vector3d& gravity,
         const FrictionCone& friction, bool include_leg_gravity, double characteristic_length,
         const std::string& backend) {
        return StaticMargin(MakeStanding(robot, feet, mass, com, p_WO, gravity, friction, include_leg_gravity), shift,
                            *MakeBackend(backend), characteristic_length);
      },
      "robot"_a, "feet"_a, "mass"_a, "com"_a, "shift"_a = Eigen::Vector3d::Zero(),
      "reference_point"_a = Eigen::Vector3d::Zero(), "gravity"_a = kDefaultGravity, "friction"_a = FrictionCone{},
      "include_leg_gravity"_a = true, "characteristic_length"_a = kDefaultCharacteristicLength, "backend"_a = "dd",
      Doc(std::string("The static margin with the body moved by `shift` over the fixed feet.\n\nParameters\n"
                      "----------\n") +
          kStandingParameters + "\nshift : (3,) array, default zeros\n    The body's displacement, m.\n" +
          kStandingOptions +
          "\n{characteristic_length}\n{backend}\n\nReturns\n-------\nfloat\n"
          "    The margin of the FWP at the moved CoM, N; -inf when a foot is out of reach.\n")
          .c_str());
  m.def(
      "optimise_stance",
      [](const Robot& robot, const py::object& feet, double mass, const Eigen::Vector3d& com,
         const Eigen::Vector3d& p_WO, const Eigen::Vector3d& gravity, const FrictionCone& friction,
         bool include_leg_gravity, bool optimise_height, double search_radius, int max_evaluations, double tolerance,
         double characteristic_length, const std::string& backend) {
        StanceOptimiserOptions options;
        options.optimise_height = optimise_height;
        options.search_radius = search_radius;
        options.max_evaluations = max_evaluations;
        options.tolerance = tolerance;
        options.characteristic_length = characteristic_length;
        return OptimiseStance(MakeStanding(robot, feet, mass, com, p_WO, gravity, friction, include_leg_gravity),
                              *MakeBackend(backend), options);
      },
      "robot"_a, "feet"_a, "mass"_a, "com"_a, "reference_point"_a = Eigen::Vector3d::Zero(),
      "gravity"_a = kDefaultGravity, "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true,
      "optimise_height"_a = false, "search_radius"_a = 0.25, "max_evaluations"_a = 300, "tolerance"_a = 1e-4,
      "characteristic_length"_a = kDefaultCharacteristicLength, "backend"_a = "dd",
      Doc(std::string("The CoM that maximises the static margin with the feet fixed (NLopt COBYLA).\n\n"
                      "Parameters\n----------\n") +
          kStandingParameters + "\n" + kStandingOptions + R"doc(
optimise_height : bool, default False
    Whether z moves too (else only x, y).
search_radius : float, default 0.25
    How far from `com` the search goes, m.
max_evaluations : int, default 300
    The most margins computed.
tolerance : float, default 1e-4
    Stop when a step moves the CoM less than this, m.
{characteristic_length}
{backend}

Returns
-------
StanceOptimum
)doc")
          .c_str());
}

}  // namespace

void BindRegions(py::module_& m) {
  BindRegionClass(m);
  BindRegionRoutes(m);
  BindOptimiser(m);
}

}  // namespace actpoly::python
