// Wrench queries: the required wrench, containment, margins, binding limits.

#include "actpoly/wrench/feasibility.h"

#include "actpoly/geometry/tolerances.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

/** What `margin` answers: the margin and, given the stance, the limits that
 * bind on the closest facet. */
struct MarginAnswer {
  WrenchMargin margin;
  std::vector<BindingLimits> binding;
};

std::string Number(double x) { return py::repr(py::float_(x)); }

Eigen::Matrix3Xd ForceColumns(const LiftedContainment& c) {
  Eigen::Matrix3Xd forces(3, static_cast<Eigen::Index>(c.forces.size()));
  for (std::size_t i = 0; i < c.forces.size(); ++i) forces.col(static_cast<Eigen::Index>(i)) = c.forces[i];
  return forces;
}

void BindResults(py::module_& m) {
  py::class_<LiftedContainment>(m, "Containment",
                                R"doc(Whether a wrench is feasible, and the contact forces that make it.

Returned by `contains_lifted` and `LiftedLp.contains`.
)doc")
      .def_readonly("feasible", &LiftedContainment::feasible, "bool: some contact forces within every limit make w")
      .def_property_readonly("forces", &ForceColumns,
                             "(3, L) array: one contact force per column (N, the stance's order), when feasible; "
                             "chosen to keep every limit as slack as possible")
      .def_readonly("slack", &LiftedContainment::slack, "float: the smallest slack of those forces' limits, N")
      .def("__repr__", [](const LiftedContainment& c) {
        return "Containment(feasible=" + std::string(c.feasible ? "True" : "False") + ", forces=<3x" +
               std::to_string(c.forces.size()) + ">, slack=" + Number(c.slack) + ")";
      });
  py::class_<BindingLimits>(m, "BindingLimits", "One contact's limits that are tight on an FWP facet.")
      .def_readonly("contact", &BindingLimits::contact, "str: the contact")
      .def_readonly("torque_limits", &BindingLimits::torque_limits, "int: its tight joint-torque rows")
      .def_readonly("friction_faces", &BindingLimits::friction_faces,
                    "int: its tight friction rows (pyramid faces, normal-force bounds)")
      .def("__repr__", [](const BindingLimits& b) {
        return "BindingLimits(contact='" + b.contact + "', torque_limits=" + std::to_string(b.torque_limits) +
               ", friction_faces=" + std::to_string(b.friction_faces) + ")";
      });
  py::class_<MarginAnswer>(m, "Margin", "The distance of a wrench to the boundary of a wrench set, and where.")
      .def_property_readonly(
          "value", [](const MarginAnswer& a) { return a.margin.margin; },
          "float: min_j (b_j - a_j.w) / |a_j| in [f; m/L], N: positive inside, negative outside, -inf off the "
          "set's affine hull")
      .def_property_readonly(
          "facet", [](const MarginAnswer& a) { return a.margin.closest_facet; }, "int: the row attaining it")
      .def_property_readonly(
          "characteristic_length", [](const MarginAnswer& a) { return a.margin.characteristic_length; },
          "float: the L used, m")
      .def_readonly("binding", &MarginAnswer::binding,
                    "list of BindingLimits: per contact, the limits tight on that facet (empty without a stance)")
      .def("__repr__", [](const MarginAnswer& a) {
        return "Margin(value=" + Number(a.margin.margin) + ", facet=" + std::to_string(a.margin.closest_facet) +
               ", binding=" + std::string(py::repr(py::cast(a.binding))) + ")";
      });
}

}  // namespace

void BindFeasibility(py::module_& m) {
  BindResults(m);
  m.def("required_wrench", &RequiredWrench, "mass"_a, "com"_a, "reference_point"_a = Eigen::Vector3d::Zero(),
        "gravity"_a = kDefaultGravity, "acceleration"_a = Eigen::Vector3d::Zero(),
        "angular_momentum_rate"_a = Eigen::Vector3d::Zero(),
        Doc(R"doc(The wrench the contacts must produce about O.

w = [m (a - g); (c - o) x m (a - g) + dL/dt] (docs/design.md §1).

Parameters
----------
{mass}
com : (3,) array
    c, the CoM position (world frame), m.
{reference_point}
{gravity}
acceleration : (3,) array, default zeros
    a, the CoM acceleration, m/s^2.
angular_momentum_rate : (3,) array, default zeros
    dL/dt about the CoM, N m.

Returns
-------
(6,) array
    [force (N); moment about O (N m)].
)doc")
            .c_str());
  m.def(
      "contains_batch",
      [](const HPolytope& P, const Eigen::MatrixXd& W, double tol) {
        return BoolArray(ContainsBatch(P, ColumnsArgument(W, P.ambient_dimension(), "wrenches"), tol));
      },
      "polytope"_a, "wrenches"_a, "tol"_a = kRelativeQueryTolerance,
      Doc(R"doc(Whether each wrench lies in a wrench set.

Parameters
----------
polytope : HPolytope
    The set (e.g. `compute_fwp(stance).h_rep`).
wrenches : (6, n) array
    The wrenches as columns (an (n, 6) array is read as rows when n != 6).
{tol}

Returns
-------
(n,) bool array
)doc")
          .c_str());
  m.def(
      "margin",
      [](const HPolytope& P, const Wrench& w, const Stance* stance, double L) {
        MarginAnswer answer{Margin(P, w, L), {}};
        if (stance != nullptr && answer.margin.closest_facet >= 0 &&
            answer.margin.closest_facet < P.num_inequalities()) {
          answer.binding = BindingLimitsOnFacet(*stance, P.A().row(answer.margin.closest_facet).transpose());
        }
        return answer;
      },
      "polytope"_a, "wrench"_a, "stance"_a = nullptr, "characteristic_length"_a = kDefaultCharacteristicLength,
      Doc(R"doc(How far a wrench is inside a wrench set, and which facet is closest.

Parameters
----------
polytope : HPolytope
    The set (an FWP, AWP or CWC H-rep), in R^6.
wrench : (6,) array
    The wrench, [N; N m].
stance : Stance, optional
    The stance the FWP is of: then `binding` names each contact's limits
    tight on the closest facet.
{characteristic_length}

Returns
-------
Margin
    value (N), facet (row), binding.
)doc")
          .c_str());
  m.def("max_scaling", &MaxScaling, "polytope"_a, "direction"_a, "tol"_a = kRelativeQueryTolerance,
        Doc(R"doc(How far along a direction the set reaches: the largest s >= 0 with s d inside.

Parameters
----------
polytope : HPolytope
    The set, in R^6.
direction : (6,) array
    d.
{tol}

Returns
-------
float
    s; inf when the ray stays inside, -1 when the origin is outside.
)doc")
            .c_str());
  m.def(
      "contains_lifted", [](const Stance& s, const Wrench& w, double tol) { return ContainsLifted(s, w, tol); },
      "stance"_a, "wrench"_a, "tol"_a = kRelativeQueryTolerance,
      Doc(R"doc(Whether a wrench is feasible, by the lifted LP.

No H-rep: an LP over the contact forces (docs/design.md §4). For many queries on
one stance, `LiftedLp` keeps its basis warm.

Parameters
----------
{stance}
{wrench}
{tol}

Returns
-------
Containment
    feasible, forces (3, L), slack.
)doc")
          .c_str());
  py::class_<LiftedLp>(m, "LiftedLp",
                       Doc(R"doc(The lifted LP of a stance, warm-started from query to query.

Parameters
----------
{stance}
slack_cap : float, default 1.0
    The largest slack (N) the LP looks for: the forces it returns keep
    every limit at least min(slack_cap, the best possible) away.
)doc")
                           .c_str())
      .def(py::init<const Stance&, double>(), "stance"_a, "slack_cap"_a = 1.0)
      .def(
          "contains", [](LiftedLp& lp, const Wrench& w, double tol) { return lp.Contains(w, tol); }, "wrench"_a,
          "tol"_a = kRelativeQueryTolerance,
          Doc(R"doc(Whether a wrench is feasible (warm start from the last query).

Parameters
----------
{wrench}
{tol}

Returns
-------
Containment
)doc")
              .c_str())
      .def_property_readonly("last_iterations", &LiftedLp::last_iterations, "int: simplex pivots of the last query");
  m.def(
      "binding_limits_on_facet", [](const Stance& s, const Wrench& a) { return BindingLimitsOnFacet(s, a); },
      "stance"_a, "normal"_a,
      Doc(R"doc(The contact limits tight on the FWP facet with this normal.

Parameters
----------
{stance}
normal : (6,) array
    a, the facet's outward normal (a row of the FWP's A).

Returns
-------
list of BindingLimits
    Per contact, its torque-limit and friction rows tight on the face of F_i
    that the facet selects.
)doc")
          .c_str());
}

}  // namespace actpoly::python
