// Friction cones, stances, force polytopes and the wrench polytopes.

#include "bindings.h"

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/stance.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly::python {
namespace {

SumMethod ParseSum(const std::string& name) {
  for (const SumMethod m :
       {SumMethod::kStructured, SumMethod::kStructuredStrict, SumMethod::kZonotope, SumMethod::kGeneric}) {
    if (ToString(m) == name) return m;
  }
  throw std::invalid_argument("method \"" + name +
                              "\": expected \"structured\", \"structured_strict\", \"zonotope\" or \"generic\"");
}

}  // namespace

void BindWrench(py::module_& m) {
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
}

}  // namespace actpoly::python
