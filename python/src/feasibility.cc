// Wrench queries: the required wrench, margins, the lifted LP, binding limits.

#include "bindings.h"

#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/feasibility.h"

namespace actpoly::python {
namespace {

py::tuple LiftedTuple(const LiftedContainment& result) {
  return py::make_tuple(result.feasible, result.forces, result.slack);
}

}  // namespace

void BindFeasibility(py::module_& m) {
  m.def("required_wrench", &RequiredWrench, "mass"_a, "com"_a, "reference_point"_a = Eigen::Vector3d::Zero(),
        "gravity"_a = kDefaultGravity, "acceleration"_a = Eigen::Vector3d::Zero(),
        "angular_momentum_rate"_a = Eigen::Vector3d::Zero());
  m.def(
      "contains_batch",
      [](const HPolytope& P, const Eigen::MatrixXd& W, double tol) { return ContainsBatch(P, W, tol); }, "polytope"_a,
      "wrenches"_a, "tol"_a = kRelativeQueryTolerance, "one bool per column of `wrenches` (6 x n)");
  m.def(
      "margin",
      [](const HPolytope& P, const Wrench& w, double L) {
        const WrenchMargin result = Margin(P, w, L);
        return py::make_tuple(result.margin, result.closest_facet);
      },
      "polytope"_a, "wrench"_a, "characteristic_length"_a = kDefaultCharacteristicLength,
      "(signed distance to the boundary in [f; m/L], the closest facet's row)");
  m.def("max_scaling", &MaxScaling, "polytope"_a, "direction"_a, "tol"_a = kRelativeQueryTolerance);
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
          "wrench"_a, "tol"_a = kRelativeQueryTolerance, "(feasible, contact forces, smallest slack)")
      .def_property_readonly("last_iterations", &LiftedLp::last_iterations);
  m.def(
      "binding_limits_on_facet",
      [](const Stance& s, const Wrench& a) {
        py::list limits;
        for (const BindingLimits& b : BindingLimitsOnFacet(s, a)) {
          limits.append(py::dict("contact"_a = b.contact, "torque_limits"_a = b.torque_limits,
                                 "friction_faces"_a = b.friction_faces));
        }
        return limits;
      },
      "stance"_a, "normal"_a,
      "for each contact, the number of its torque-limit and friction rows tight on the face of its force set "
      "that the FWP facet with this normal selects: a list of dicts (contact, torque_limits, friction_faces)");
}

}  // namespace actpoly::python
