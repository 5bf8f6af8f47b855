// Polytopes and the containment index.

#include "bindings.h"

#include "actpoly/geometry/containment_index.h"
#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/geometry/v_polytope.h"

namespace actpoly::python {

void BindGeometry(py::module_& m) {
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
           "x"_a, "tol"_a = kRelativeQueryTolerance)
      .def("is_empty", &HPolytope::IsEmpty)
      .def("is_bounded", &HPolytope::IsBounded);
  py::class_<VPolytope>(m, "VPolytope", "conv(vertices) + cone(rays); points as columns")
      .def(py::init<Eigen::MatrixXd>(), "vertices"_a)
      .def(py::init<Eigen::MatrixXd, Eigen::MatrixXd>(), "vertices"_a, "rays"_a)
      .def_property_readonly("vertices", &VPolytope::vertices)
      .def_property_readonly("rays", &VPolytope::rays)
      .def_property_readonly("ambient_dimension", &VPolytope::ambient_dimension);
  py::class_<ContainmentIndex>(m, "ContainmentIndex",
                               "an H-rep prepared for many membership queries (rows clustered by direction)")
      .def(py::init<const HPolytope&, const Eigen::VectorXd&, int>(), "polytope"_a, "reference"_a, "clusters"_a = 0)
      .def("contains",
           py::overload_cast<const Eigen::Ref<const Eigen::VectorXd>&, double>(&ContainmentIndex::Contains,
                                                                                 py::const_),
           "x"_a, "tol"_a = kRelativeQueryTolerance)
      .def("contains_batch", &ContainmentIndex::ContainsBatch, "X"_a, "tol"_a = kRelativeQueryTolerance)
      .def_property_readonly("num_clusters", &ContainmentIndex::num_clusters);
}

}  // namespace actpoly::python
