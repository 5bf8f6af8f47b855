// actpoly's Python bindings (the `actpoly._actpoly` extension; the package
// `actpoly` re-exports it). numpy arrays in and out through pybind11/eigen;
// std::invalid_argument becomes ValueError with the same message.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/containment_index.h"
#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/scenario/analysis.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/feasible_region.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/stance_optimiser.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace actpoly {
namespace {

SumMethod ParseSum(const std::string& name) {
  for (const SumMethod m :
       {SumMethod::kStructured, SumMethod::kStructuredStrict, SumMethod::kZonotope, SumMethod::kGeneric}) {
    if (ToString(m) == name) return m;
  }
  throw std::invalid_argument("method \"" + name +
                              "\": expected \"structured\", \"structured_strict\", \"zonotope\" or \"generic\"");
}

HyQLegName ParseHyQLeg(const std::string& name) {
  for (const HyQLegName leg : {HyQLegName::kLF, HyQLegName::kRF, HyQLegName::kLH, HyQLegName::kRH}) {
    if (ToString(leg) == name) return leg;
  }
  throw std::invalid_argument("leg \"" + name + "\": expected LF, RF, LH or RH");
}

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

py::tuple LiftedTuple(const LiftedContainment& result) {
  return py::make_tuple(result.feasible, result.forces, result.slack);
}

}  // namespace
}  // namespace actpoly

PYBIND11_MODULE(_actpoly, m) {
  using namespace actpoly;
  m.doc() = "actpoly: exact actuation, feasible and contact wrench polytopes of legged robots";

  // Polytopes and conversions.
  py::class_<HPolytope>(m, "HPolytope", "{x : A x <= b, C x = d}; rows unit-normalised")
      .def(py::init<Eigen::MatrixXd, Eigen::VectorXd>(), "A"_a, "b"_a)
      .def(py::init<Eigen::MatrixXd, Eigen::VectorXd, Eigen::MatrixXd, Eigen::VectorXd>(), "A"_a, "b"_a, "C"_a, "d"_a)
      .def_property_readonly("A", &HPolytope::A)
      .def_property_readonly("b", &HPolytope::b)
      .def_property_readonly("C", &HPolytope::C)
      .def_property_readonly("d", &HPolytope::d)
      .def_property_readonly("ambient_dimension", &HPolytope::ambient_dimension)
      .def_property_readonly("num_inequalities", &HPolytope::num_inequalities)
      .def("contains", [](const HPolytope& P, const Eigen::VectorXd& x, double tol) { return P.Contains(x, tol); },
           "x"_a, "tol"_a = 1e-9)
      .def("is_empty", &HPolytope::IsEmpty)
      .def("is_bounded", &HPolytope::IsBounded);
  py::class_<VPolytope>(m, "VPolytope", "conv(vertices) + cone(rays); points as columns")
      .def(py::init<Eigen::MatrixXd>(), "vertices"_a)
      .def(py::init<Eigen::MatrixXd, Eigen::MatrixXd>(), "vertices"_a, "rays"_a)
      .def_property_readonly("vertices", &VPolytope::vertices)
      .def_property_readonly("rays", &VPolytope::rays)
      .def_property_readonly("ambient_dimension", &VPolytope::ambient_dimension);
  py::class_<Conversion>(m, "Conversion", "both representations, their incidence, a status and diagnostics")
      .def_property_readonly("status", [](const Conversion& c) { return std::string(ToString(c.status)); })
      .def_property_readonly("succeeded", &Conversion::succeeded)
      .def_readonly("h_rep", &Conversion::h_rep)
      .def_readonly("v_rep", &Conversion::v_rep)
      .def_property_readonly("facet_vertices", [](const Conversion& c) { return c.incidence.facet_vertices; })
      .def_property_readonly("dimension", &Conversion::dimension)
      .def_property_readonly("backend", [](const Conversion& c) { return c.diagnostics.backend; })
      .def_property_readonly("exact_fallback", [](const Conversion& c) { return c.diagnostics.exact_fallback; })
      .def_property_readonly("message", [](const Conversion& c) { return c.diagnostics.message; });
  m.def("known_backends", &KnownBackends);
  m.def("to_h_representation",
        [](const VPolytope& P, const std::string& backend) { return ToHRepresentation(P, *MakeBackend(backend)); },
        "polytope"_a, "backend"_a = "dd");
  m.def("to_v_representation",
        [](const HPolytope& P, const std::string& backend) { return ToVRepresentation(P, *MakeBackend(backend)); },
        "polytope"_a, "backend"_a = "dd");

  // Legs and robots.
  py::class_<LegModel, std::shared_ptr<LegModel>>(m, "LegModel")
      .def_property_readonly("name", &LegModel::name)
      .def_property_readonly("num_joints", &LegModel::num_joints)
      .def_property_readonly("q_min", &LegModel::q_min)
      .def_property_readonly("q_max", &LegModel::q_max)
      .def_property_readonly("tau_min", &LegModel::tau_min)
      .def_property_readonly("tau_max", &LegModel::tau_max)
      .def(
          "compute",
          [](const LegModel& leg, const Eigen::VectorXd& q) {
            LegKinematics k = leg.MakeKinematics();
            leg.Compute(q, k);
            return py::make_tuple(Eigen::Vector3d(k.p_WF), Eigen::MatrixXd(k.J_WF), Eigen::VectorXd(k.g));
          },
          "q"_a, "(p_WF, J_WF, g) at q")
      .def(
          "inverse_kinematics",
          [](const LegModel& leg, const Eigen::Vector3d& p) {
            const IkResult ik = leg.InverseKinematics(p);
            if (!ik.ok()) throw std::invalid_argument(ik.message);
            return ik.q;
          },
          "p_WF"_a, "joint angles within the limits; ValueError saying why there are none");
  py::class_<HyQLeg, LegModel, std::shared_ptr<HyQLeg>>(m, "HyQLeg")
      .def(py::init([](const std::string& leg, const Eigen::Vector3d& tau) {
             return std::make_shared<HyQLeg>(ParseHyQLeg(leg), tau);
           }),
           "leg"_a, "tau_limit"_a = HyQDefaultTorqueLimits());
  py::class_<CallbackLeg, LegModel, std::shared_ptr<CallbackLeg>>(m, "CallbackLeg",
                                                                  "a leg given by Python functions p(q), J(q), g(q)")
      .def(py::init([](std::string name, CallbackLeg::Position p, CallbackLeg::Jacobian J, Eigen::VectorXd q_min,
                       Eigen::VectorXd q_max, Eigen::VectorXd tau_min, Eigen::VectorXd tau_max,
                       CallbackLeg::Torques g) {
             return std::make_shared<CallbackLeg>(std::move(name), std::move(p), std::move(J), std::move(q_min),
                                                  std::move(q_max), std::move(tau_min), std::move(tau_max),
                                                  std::move(g));
           }),
           "name"_a, "foot_position"_a, "foot_jacobian"_a, "q_min"_a, "q_max"_a, "tau_min"_a, "tau_max"_a,
           "gravity_torques"_a = nullptr);
  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot")
      .def(py::init([](std::string name, const std::vector<std::shared_ptr<LegModel>>& legs, double mass) {
             return std::make_shared<Robot>(std::move(name),
                                            std::vector<std::shared_ptr<const LegModel>>(legs.begin(), legs.end()),
                                            mass);
           }),
           "name"_a, "legs"_a, "mass"_a)
      .def_property_readonly("name", &Robot::name)
      .def_property_readonly("mass", &Robot::mass)
      .def_property_readonly("leg_names", [](const Robot& r) {
        std::vector<std::string> names;
        for (const auto& leg : r.legs()) names.push_back(leg->name());
        return names;
      })
      .def("leg", [](const Robot& r, const std::string& name) {
        // The leg shares ownership with the robot's list.
        for (const auto& leg : r.legs()) {
          if (leg->name() == name) return std::const_pointer_cast<LegModel>(leg);
        }
        (void)r.leg(name);  // throws, listing the legs
        return std::shared_ptr<LegModel>();
      });
  m.def("make_hyq", [](const Eigen::Vector3d& tau) { return std::make_shared<Robot>(MakeHyQ(tau)); },
        "tau_limit"_a = HyQDefaultTorqueLimits());
  m.def(
      "load_urdf_robot",
      [](const std::string& path, const std::string& base, const std::vector<std::pair<std::string, std::string>>& feet,
         bool gravity) {
        UrdfLegOptions options;
        if (!gravity) options.gravity.setZero();
        return std::make_shared<Robot>(MakeUrdfRobot(UrdfDescription::FromFile(path), base, feet, options));
      },
      "path"_a, "base_link"_a, "feet"_a, "leg_gravity"_a = true, "feet: a list of (leg name, foot link)");

  // Contacts, stances and wrench polytopes.
  py::class_<FrictionCone>(m, "FrictionCone")
      .def(py::init([](double mu, int edges, const std::string& approximation, const Eigen::Vector3d& normal,
                       double f_min, double f_max) {
             FrictionCone cone{normal, mu, edges, ParseConeApproximation(approximation), f_min, f_max};
             cone.Validate();
             return cone;
           }),
           "mu"_a = 0.8, "edges"_a = 4, "approximation"_a = "inner", "normal"_a = Eigen::Vector3d::UnitZ(),
           "f_min"_a = 0.0, "f_max"_a = std::numeric_limits<double>::infinity())
      .def_readonly("mu", &FrictionCone::mu)
      .def_readonly("edges", &FrictionCone::edges)
      .def("to_h_polytope", &FrictionCone::ToHPolytope)
      .def("edge_rays", [](const FrictionCone& c) { return Eigen::MatrixXd(c.EdgeRays()); });
  py::class_<Stance>(m, "Stance")
      .def(py::init([](const std::vector<std::tuple<std::string, Eigen::Vector3d, HPolytope, FrictionCone>>& contacts,
                       const Eigen::Vector3d& p_WO, const std::string& backend) {
             std::vector<Contact> list;
             for (const auto& [name, p, actuation, cone] : contacts) list.push_back({name, p, actuation, cone});
             return Stance(list, p_WO, *MakeBackend(backend));
           }),
           "contacts"_a, "reference_point"_a = Eigen::Vector3d::Zero(), "backend"_a = "dd",
           "contacts: a list of (name, position, actuation HPolytope, FrictionCone)")
      .def_property_readonly("num_contacts", &Stance::num_contacts)
      .def_property_readonly("reference_point", &Stance::p_WO)
      .def_property_readonly("contact_names", [](const Stance& s) {
        std::vector<std::string> names;
        for (const ContactSets& c : s.contacts()) names.push_back(c.name);
        return names;
      })
      .def("position", [](const Stance& s, int i) { return Eigen::Vector3d(s.contacts().at(i).p_WC); })
      .def("actuation", [](const Stance& s, int i) { return s.contacts().at(i).actuation; })
      .def("feasible_forces", [](const Stance& s, int i) { return s.contacts().at(i).feasible; })
      .def("cone_edges", [](const Stance& s, int i) { return Eigen::MatrixXd(s.contacts().at(i).cone_edges); })
      .def("wrench_map", [](const Stance& s, int i) { return Eigen::MatrixXd(s.G(i)); });
  m.def(
      "robot_stance",
      [](const Robot& robot, const std::vector<std::pair<std::string, Eigen::Vector3d>>& feet,
         const FrictionCone& friction, bool include_leg_gravity, const Eigen::Vector3d& p_WO,
         const std::string& backend) {
        std::vector<FootContact> foot_contacts;
        for (const auto& [leg, p] : feet) foot_contacts.emplace_back(leg, p);
        return Stance(Contacts(MakeRobotContacts(robot, foot_contacts, friction, include_leg_gravity)), p_WO,
                      *MakeBackend(backend));
      },
      "robot"_a, "feet"_a, "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true,
      "reference_point"_a = Eigen::Vector3d::Zero(), "backend"_a = "dd",
      "the stance of `robot` on `feet` (a list of (leg, foot position)): IK, Jacobians, force sets");
  m.def("actuation_h_representation", &ActuationHRepresentation, "J"_a, "g"_a, "tau_min"_a, "tau_max"_a);
  m.def(
      "actuation_vertices",
      [](const Eigen::MatrixXd& J, const Eigen::VectorXd& g, const Eigen::VectorXd& tau_min,
         const Eigen::VectorXd& tau_max, const std::string& method) {
        ActuationStatus status;
        std::string why;
        Eigen::MatrixXd V = ActuationVertices(J, g, tau_min, tau_max, ParseActuationMethod(method), &status, &why);
        if (status != ActuationStatus::kOk) throw std::invalid_argument("actuation_vertices: " + why);
        return V;
      },
      "J"_a, "g"_a, "tau_min"_a, "tau_max"_a, "method"_a = "chiacchio",
      "the vertices (3 x k) of the leg's force polytope by \"vertex_mapping\", \"pseudo_inverse\" or "
      "\"chiacchio\" (seed Eqs. 4-5, Chiacchio et al. 1997); ValueError when the method does not apply");
  m.def(
      "actuation_polytope",
      [](const Eigen::MatrixXd& J, const Eigen::VectorXd& g, const Eigen::VectorXd& tau_min,
         const Eigen::VectorXd& tau_max, const std::string& method, const std::string& backend) {
        ActuationPolytope P =
            ComputeActuationPolytope(J, g, tau_min, tau_max, ParseActuationMethod(method), *MakeBackend(backend));
        if (P.status != ActuationStatus::kOk) throw std::invalid_argument("actuation_polytope: " + P.message);
        return P.polytope;
      },
      "J"_a, "g"_a, "tau_min"_a, "tau_max"_a, "method"_a = "hrep", "backend"_a = "dd",
      "the leg's force polytope as a Conversion, by any of the four methods");
  m.def(
      "compute_awp",
      [](const Stance& s, const std::string& method, const std::string& backend, bool with_vertices) {
        return ComputeAWP(s, ParseSum(method), *MakeBackend(backend), with_vertices);
      },
      "stance"_a, "method"_a = "zonotope", "backend"_a = "dd", "with_vertices"_a = false);
  m.def(
      "compute_fwp",
      [](const Stance& s, const std::string& method, const std::string& backend, bool with_vertices) {
        return ComputeFWP(s, ParseSum(method), *MakeBackend(backend), with_vertices);
      },
      "stance"_a, "method"_a = "structured", "backend"_a = "dd", "with_vertices"_a = false);
  m.def(
      "compute_cwc", [](const Stance& s, const std::string& backend) { return ComputeCWC(s, *MakeBackend(backend)); },
      "stance"_a, "backend"_a = "dd");

  // Queries and regions.
  m.def("required_wrench", &RequiredWrench, "mass"_a, "com"_a, "reference_point"_a = Eigen::Vector3d::Zero(),
        "gravity"_a = kDefaultGravity, "acceleration"_a = Eigen::Vector3d::Zero(),
        "angular_momentum_rate"_a = Eigen::Vector3d::Zero());
  m.def(
      "contains_batch",
      [](const HPolytope& P, const Eigen::MatrixXd& W, double tol) { return ContainsBatch(P, W, tol); }, "polytope"_a,
      "wrenches"_a, "tol"_a = 1e-9, "one bool per column of `wrenches` (6 x n)");
  m.def(
      "margin",
      [](const HPolytope& P, const Wrench& w, double L) {
        const WrenchMargin result = Margin(P, w, L);
        return py::make_tuple(result.margin, result.closest_facet);
      },
      "polytope"_a, "wrench"_a, "characteristic_length"_a = kDefaultCharacteristicLength,
      "(signed distance to the boundary in [f; m/L], the closest facet's row)");
  m.def("max_scaling", &MaxScaling, "polytope"_a, "direction"_a, "tol"_a = 1e-9);
  py::class_<ContainmentIndex>(m, "ContainmentIndex",
                               "an H-rep prepared for many membership queries (rows clustered by direction)")
      .def(py::init<const HPolytope&, const Eigen::VectorXd&, int>(), "polytope"_a, "reference"_a, "clusters"_a = 0)
      .def("contains",
           py::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&, double>(&ContainmentIndex::Contains,
                                                                                 py::const_),
           "x"_a, "tol"_a = 1e-9)
      .def("contains_batch", &ContainmentIndex::ContainsBatch, "X"_a, "tol"_a = 1e-9)
      .def_property_readonly("num_clusters", &ContainmentIndex::num_clusters);
  m.def(
      "contains_lifted",
      [](const Stance& s, const Wrench& w) {
        const LiftedContainment result = ContainsLifted(s, w);
        return py::make_tuple(result.feasible, result.forces);
      },
      "stance"_a, "wrench"_a, "(feasible, contact forces realising the wrench) by the lifted LP, no H-rep");
  py::class_<LiftedLp>(m, "LiftedLp", "the lifted LP of a stance, warm-started from query to query")
      .def(py::init<const Stance&, double>(), "stance"_a, "slack_cap"_a = 1.0)
      .def(
          "contains", [](LiftedLp& lp, const Wrench& w, double tol) { return LiftedTuple(lp.Contains(w, tol)); },
          "wrench"_a, "tol"_a = 1e-9, "(feasible, contact forces, smallest slack)")
      .def_property_readonly("last_iterations", &LiftedLp::last_iterations);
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

  // Scenario files: the RESULT.json document as text (actpoly.analyze_scenario parses it).
  m.def(
      "analyze_scenario_json", [](const std::string& path) { return AnalysisJson(Analyze(LoadScenario(path))); },
      "path"_a);
  m.def(
      "scenario_json", [](const std::string& path) { return ScenarioJson(LoadScenario(path)); }, "path"_a,
      "the scenario file with every default written out");
  m.def("save_scenario_json", &SaveScenario, "json_text"_a, "path"_a,
        "validates the scenario text, then writes it (nothing is written when it is invalid)");
}
