// Polytopes and the containment index.

#include "actpoly/geometry/containment_index.h"
#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/geometry/v_polytope.h"
#include "bindings.h"

namespace actpoly::python {

void BindGeometry(py::module_& m) {
  py::class_<HPolytope>(m, "HPolytope", R"doc(A polyhedron {x : A x <= b, C x = d} (an H-representation).

Rows are normalised to unit length on construction; an empty C means no
equalities. The FWP, AWP and CWC come back as one of these (`Conversion.h_rep`).

Parameters
----------
A : (m, n) array
    Inequality normals, one row per inequality.
b : (m,) array
    Inequality offsets.
C : (p, n) array, optional
    Equality rows (for a lower-dimensional set).
d : (p,) array, optional
    Equality offsets.
)doc")
      .def(py::init<Eigen::MatrixXd, Eigen::VectorXd>(), "A"_a, "b"_a)
      .def(py::init<Eigen::MatrixXd, Eigen::VectorXd, Eigen::MatrixXd, Eigen::VectorXd>(), "A"_a, "b"_a, "C"_a, "d"_a)
      .def_property_readonly("A", &HPolytope::A, "(m, n) array: the unit inequality normals")
      .def_property_readonly("b", &HPolytope::b, "(m,) array: the inequality offsets")
      .def_property_readonly("C", &HPolytope::C, "(p, n) array: the equality rows (p = 0 for a full-dimensional set)")
      .def_property_readonly("d", &HPolytope::d, "(p,) array: the equality offsets")
      .def_property_readonly("ambient_dimension", &HPolytope::ambient_dimension, "int: n, the space's dimension")
      .def_property_readonly("num_inequalities", &HPolytope::num_inequalities, "int: m, the number of rows of A")
      .def(
          "contains", [](const HPolytope& P, const Eigen::VectorXd& x, double tol) { return P.Contains(x, tol); },
          "x"_a, "tol"_a = kRelativeQueryTolerance, R"doc(Whether x satisfies every row.

Parameters
----------
x : (n,) array
    The point.
tol : float, default 1e-9
    Allowed violation, relative to the scale of b and x.

Returns
-------
bool
    True when A x <= b + tol and |C x - d| <= tol.
)doc")
      .def("is_empty", &HPolytope::IsEmpty, R"doc(Whether no point satisfies the rows (an LP decides).

Returns
-------
bool
)doc")
      .def("is_bounded", &HPolytope::IsBounded, R"doc(Whether the set has no rays (an LP decides).

Returns
-------
bool
)doc");
  py::class_<VPolytope>(m, "VPolytope", R"doc(A polyhedron conv(vertices) + cone(rays) (a V-representation).

Parameters
----------
vertices : (n, k) array
    The points, as columns.
rays : (n, r) array, optional
    Directions of unboundedness, as columns.
)doc")
      .def(py::init<Eigen::MatrixXd>(), "vertices"_a)
      .def(py::init<Eigen::MatrixXd, Eigen::MatrixXd>(), "vertices"_a, "rays"_a)
      .def_property_readonly("vertices", &VPolytope::vertices, "(n, k) array: the points, as columns")
      .def_property_readonly("rays", &VPolytope::rays, "(n, r) array: the rays, as columns (r = 0 for a polytope)")
      .def_property_readonly("ambient_dimension", &VPolytope::ambient_dimension, "int: n, the space's dimension");
  py::class_<ContainmentIndex>(m, "ContainmentIndex", R"doc(An H-rep prepared for many membership queries.

Rows are clustered by direction around a reference point inside the set, so
that a query reads only the clusters that can reject it; the answers are
those of `HPolytope.contains`.

Parameters
----------
polytope : HPolytope
    The set (e.g. the FWP's H-rep).
reference : (n,) array
    A point inside it (e.g. the static wrench of the nominal CoM).
clusters : int, default 0
    Number of clusters; 0 chooses about sqrt(m).
)doc")
      .def(py::init<const HPolytope&, const Eigen::VectorXd&, int>(), "polytope"_a, "reference"_a, "clusters"_a = 0)
      .def(
          "contains",
          [](const ContainmentIndex& index, const Eigen::VectorXd& x, double tol) { return index.Contains(x, tol); },
          "x"_a, "tol"_a = kRelativeQueryTolerance, R"doc(Whether x lies in the set.

Parameters
----------
x : (n,) array
    The point.
tol : float, default 1e-9
    Allowed violation, relative to the scale of the rows.

Returns
-------
bool
)doc")
      .def(
          "contains_batch",
          [](const ContainmentIndex& index, const Eigen::MatrixXd& X, double tol) {
            return BoolArray(index.ContainsBatch(ColumnsArgument(X, index.ambient_dimension(), "X"), tol));
          },
          "X"_a, "tol"_a = kRelativeQueryTolerance, R"doc(Whether each point lies in the set.

Parameters
----------
X : (n, k) array
    The points as columns (a (k, n) array is read as rows when k != n).
tol : float, default 1e-9
    Allowed violation, relative to the scale of the rows.

Returns
-------
(k,) bool array
)doc")
      .def_property_readonly("num_clusters", &ContainmentIndex::num_clusters, "int: the clusters of rows");
}

}  // namespace actpoly::python
