// Force polytopes of one leg and the wrench polytopes of a stance.

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "bindings.h"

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

constexpr const char* kLegParameters = R"doc(J : (3, n) array
    The foot's linear Jacobian, m/rad.
g : (n,) array
    The leg's gravity (or h, dynamic) torques, N m.
tau_min, tau_max : (n,) array
    Joint-torque limits, N m.)doc";

constexpr const char* kSumMethodDoc = R"doc(    "structured" (the Minkowski walk over the summands' faces, with the
    exact walk where it meets a tie its tolerances cannot settle), "structured_strict" (the walk, no fallback), "zonotope" (the
    closed form for
    parallelepipeds: the AWP of 3-joint legs) or "generic" (the hull of all
    vertex sums by `backend`).)doc";

std::string SumDoc(const char* summary, const char* method_default) {
  return Doc(std::string(summary) + R"doc(

Parameters
----------
{stance}
method : str, default ")doc" +
             method_default + "\"\n" + kSumMethodDoc + R"doc(
{backend}
with_vertices : bool, default False
    Whether v_rep and facet_vertices are filled too.

Returns
-------
Conversion
    The H-rep in [force (N); moment about O (N m)], status "empty" when a
    contact has no feasible force.
)doc");
}

void BindLegPolytopes(py::module_& m) {
  m.def("actuation_h_representation", &ActuationHRepresentation, "J"_a, "g"_a, "tau_min"_a, "tau_max"_a,
        (std::string(R"doc(The rows of a leg's force polytope P = {f : tau_min <= g - J^T f <= tau_max}.

Parameters
----------
)doc") + kLegParameters +
         R"doc(

Returns
-------
HPolytope
    [-J^T; J^T] f <= [tau_max - g; g - tau_min], in N.
)doc")
            .c_str());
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
      (std::string(R"doc(The vertices of a leg's force polytope by a vertex method (seed Eqs. 4-5).

Raises ValueError when the method does not apply (e.g. a singular J).

Parameters
----------
)doc") +
       kLegParameters + R"doc(
method : str, default "chiacchio"
    "vertex_mapping" (J^-T of the torque box's corners, n = 3),
    "pseudo_inverse" ((J^T)^+ of the corners; a superset for n > 3) or
    "chiacchio" (Chiacchio et al. 1997: exact for n >= 3).

Returns
-------
(3, k) array
    The vertices, N, as columns.
)doc")
          .c_str());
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
      Doc(std::string(R"doc(A leg's force polytope in both representations.

Parameters
----------
)doc") + kLegParameters +
          R"doc(
method : str, default "hrep"
    "hrep" (the rows, converted by `backend`), or one of actuation_vertices'
    methods (the vertices, whose hull `backend` forms).
{backend}

Returns
-------
Conversion
    In N.
)doc")
          .c_str());
}

}  // namespace

void BindWrench(py::module_& m) {
  BindLegPolytopes(m);
  m.def(
      "compute_awp",
      [](const Stance& s, const std::string& method, const std::string& backend, bool with_vertices) {
        return ComputeAWP(s, ParseSum(method), *MakeBackend(backend), with_vertices);
      },
      "stance"_a, "method"_a = "zonotope", "backend"_a = "dd", "with_vertices"_a = false,
      SumDoc("The actuation wrench polytope AWP = sum_i G_i P_i (torque limits only).", "zonotope").c_str());
  m.def(
      "compute_fwp",
      [](const Stance& s, const std::string& method, const std::string& backend, bool with_vertices) {
        return ComputeFWP(s, ParseSum(method), *MakeBackend(backend), with_vertices);
      },
      "stance"_a, "method"_a = "structured", "backend"_a = "dd", "with_vertices"_a = false,
      SumDoc("The feasible wrench polytope FWP = sum_i G_i (P_i ∩ C_i): torque and friction limits.", "structured")
          .c_str());
  m.def(
      "compute_cwc", [](const Stance& s, const std::string& backend) { return ComputeCWC(s, *MakeBackend(backend)); },
      "stance"_a, "backend"_a = "dd",
      Doc(R"doc(The contact wrench cone CWC = sum_i G_i C_i (friction only).

Parameters
----------
{stance}
{backend}

Returns
-------
Conversion
    A cone with apex at the origin: its facets through 0 (status
    "unbounded": it has rays).
)doc")
          .c_str());
}

}  // namespace actpoly::python
