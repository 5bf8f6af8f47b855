// Friction cones and stances.

#include "actpoly/wrench/stance.h"

#include <limits>

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/robot_stance.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

std::string Number(double x) { return py::repr(py::float_(x)); }

std::string FrictionConeRepr(const FrictionCone& c) {
  const Eigen::Vector3d n = c.normal;
  return "FrictionCone(mu=" + Number(c.mu) + ", edges=" + std::to_string(c.edges) + ", approximation='" +
         std::string(ToString(c.approximation)) + "' (faces at mu'=" + Number(c.face_mu()) + "), normal=[" +
         Number(n.x()) + ", " + Number(n.y()) + ", " + Number(n.z()) + "], f_min=" + Number(c.f_min) +
         ", f_max=" + Number(c.f_max) + ")";
}

void BindFrictionCone(py::module_& m) {
  py::class_<FrictionCone>(m, "FrictionCone", R"doc(A linearised friction cone: a pyramid of k faces about the normal.

The default is the *inner* pyramid, inscribed in the cone of friction
coefficient mu: its faces are at mu' = mu cos(pi/k) (0.566 for mu = 0.8,
k = 4), so every force it allows is inside the true cone. jet-leg's default
is the *outer* (circumscribed) pyramid, mu' = mu; pymanoid's
`contact.friction` is the inner one. The outer pyramid gives a larger,
optimistic region (about 5 % larger for HyQ); choose it with
approximation="outer" to compare.

Parameters
----------
mu : float, default 0.8
    Friction coefficient, 0 < mu <= 1e6.
edges : int, default 4
    k, the pyramid's faces (3 <= k <= 16).
approximation : str, default "inner"
    "inner" (inscribed, faces at mu cos(pi/k)) or "outer" (circumscribed,
    faces at mu).
normal : (3,) array, default [0, 0, 1]
    The contact normal (normalised on use).
f_min : float, default 0
    Lower bound on the normal force, N.
f_max : float, default inf
    Upper bound on the normal force, N.
)doc")
      .def(py::init([](double mu, int edges, const std::string& approximation, const Eigen::Vector3d& normal,
                       double f_min, double f_max) {
             FrictionCone cone{normal, mu, edges, ParseConeApproximation(approximation), f_min, f_max};
             cone.Validate();
             return cone;
           }),
           "mu"_a = 0.8, "edges"_a = 4, "approximation"_a = "inner", "normal"_a = Eigen::Vector3d::UnitZ(),
           "f_min"_a = 0.0, "f_max"_a = std::numeric_limits<double>::infinity())
      .def_readonly("mu", &FrictionCone::mu, "float: the friction coefficient mu")
      .def_readonly("edges", &FrictionCone::edges, "int: k, the pyramid's faces")
      .def_property_readonly(
          "approximation", [](const FrictionCone& c) { return std::string(ToString(c.approximation)); },
          "str: \"inner\" or \"outer\"")
      .def_property_readonly("face_mu", &FrictionCone::face_mu,
                             "float: mu', the faces' coefficient: mu cos(pi/k) (inner) or mu (outer)")
      .def_readonly("normal", &FrictionCone::normal, "(3,) array: the contact normal")
      .def_readonly("f_min", &FrictionCone::f_min, "float: lower bound on the normal force, N")
      .def_readonly("f_max", &FrictionCone::f_max, "float: upper bound on the normal force, N (inf: none)")
      .def("to_h_polytope", &FrictionCone::ToHPolytope, R"doc(The pyramid as rows (with its normal-force bounds).

Returns
-------
HPolytope
    k face rows, plus the f_min and f_max rows when they bound.
)doc")
      .def(
          "edge_rays", [](const FrictionCone& c) { return Eigen::MatrixXd(c.EdgeRays()); }, R"doc(The pyramid's edges.

Returns
-------
(3, k) array
    Unit edge directions, as columns.
)doc")
      .def("__repr__", &FrictionConeRepr);
}

constexpr const char* kContactParameter = R"doc(contact : str or int
    The contact's name (e.g. "LF") or its index.)doc";

py::class_<Stance> BindStanceClass(py::module_& m) {
  return py::class_<Stance>(m, "Stance",
                            Doc(R"doc(The contacts of one stance, with each contact's force sets.

Made by `robot_stance` from a robot and its feet, or here from each
contact's actuation polytope P (an H-rep, e.g. `actuation_h_representation`)
and friction cone. Constructing it converts P and F = P ∩ C once.

Parameters
----------
contacts : list of tuples
    (name, position (3,) m, actuation HPolytope, FrictionCone) per contact.
{reference_point}
{backend}
)doc")
                                .c_str())
      .def(py::init([](const std::vector<std::tuple<std::string, Eigen::Vector3d, HPolytope, FrictionCone>>& contacts,
                       const Eigen::Vector3d& p_WO, const std::string& backend) {
             std::vector<Contact> list;
             for (const auto& [name, p, actuation, cone] : contacts) list.push_back({name, p, actuation, cone});
             return Stance(list, p_WO, *MakeBackend(backend));
           }),
           "contacts"_a, "reference_point"_a = Eigen::Vector3d::Zero(), "backend"_a = "dd")
      .def_property_readonly("num_contacts", &Stance::num_contacts, "int: the contacts")
      .def_property_readonly("reference_point", &Stance::p_WO, "(3,) array: O, the moments' reference point, m")
      .def_property_readonly(
          "contact_names",
          [](const Stance& s) {
            std::vector<std::string> names;
            for (const ContactSets& c : s.contacts()) names.push_back(c.name);
            return names;
          },
          "list of str: the contacts, in order");
}

void BindStanceContacts(py::class_<Stance>& stance) {
  const auto contact_doc = [](const char* summary, const char* returns) {
    return std::string(summary) + "\n\nParameters\n----------\n" + kContactParameter + "\n\nReturns\n-------\n" +
           returns + "\n";
  };
  stance
      .def(
          "position",
          [](const Stance& s, const py::object& c) {
            return Eigen::Vector3d(s.contacts()[ContactArgument(s, c)].p_WC);
          },
          "contact"_a, contact_doc("The contact's position.", "(3,) array\n    World frame, m.").c_str())
      .def(
          "actuation",
          [](const Stance& s, const py::object& c) { return s.contacts()[ContactArgument(s, c)].actuation; },
          "contact"_a,
          contact_doc("The contact's actuation polytope P (forces the joint torques allow).", "Conversion\n    In N.")
              .c_str())
      .def(
          "feasible_forces",
          [](const Stance& s, const py::object& c) { return s.contacts()[ContactArgument(s, c)].feasible; },
          "contact"_a,
          contact_doc("The contact's feasible forces F = P ∩ C.", "Conversion\n    In N; status \"empty\" when none.")
              .c_str())
      .def(
          "cone_edges",
          [](const Stance& s, const py::object& c) {
            return Eigen::MatrixXd(s.contacts()[ContactArgument(s, c)].cone_edges);
          },
          "contact"_a, contact_doc("The contact's friction-pyramid edges.", "(3, k) array\n    Unit columns.").c_str())
      .def(
          "wrench_map",
          [](const Stance& s, const py::object& c) { return Eigen::MatrixXd(s.G(ContactArgument(s, c))); }, "contact"_a,
          contact_doc("G_i, the map of the contact's force to the wrench about O: [I; [p_i - o]x].", "(6, 3) array")
              .c_str());
}

}  // namespace

void BindStance(py::module_& m) {
  BindFrictionCone(m);
  py::class_<Stance> stance = BindStanceClass(m);
  BindStanceContacts(stance);
  m.def(
      "robot_stance",
      [](const Robot& robot, const py::object& feet, const FrictionCone& friction, bool include_leg_gravity,
         const Eigen::Vector3d& gravity, const Eigen::Vector3d& p_WO, const std::string& backend) {
        std::vector<FootContact> foot_contacts;
        for (const auto& [leg, p] : FeetArgument(feet)) foot_contacts.emplace_back(leg, p);
        return Stance(
            Contacts(MakeRobotContacts(robot, foot_contacts, friction, LegGravity(include_leg_gravity, gravity))), p_WO,
            *MakeBackend(backend));
      },
      "robot"_a, "feet"_a, "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true, "gravity"_a = kDefaultGravity,
      "reference_point"_a = Eigen::Vector3d::Zero(), "backend"_a = "dd",
      Doc(R"doc(The stance of a robot on its feet: IK, Jacobians and each leg's force sets.

Parameters
----------
{robot}
{feet}
{friction}
{include_leg_gravity}
{gravity}
{reference_point}
{backend}

Returns
-------
Stance
)doc")
          .c_str());
}

}  // namespace actpoly::python
