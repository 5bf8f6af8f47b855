// Conversions between H- and V-representations, by backend name.

#include "actpoly/backends/backend.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

std::string ConversionRepr(const Conversion& c) {
  std::string s = "Conversion(status='" + std::string(ToString(c.status)) +
                  "', dimension=" + std::to_string(c.dimension()) +
                  ", facets=" + (c.h_rep ? std::to_string(c.h_rep->num_inequalities()) : std::string("None")) +
                  ", vertices=" + (c.v_rep ? std::to_string(c.v_rep->vertices().cols()) : std::string("None")) +
                  ", backend='" + c.diagnostics.backend + "'";
  if (!c.diagnostics.message.empty()) s.append(", message='").append(c.diagnostics.message).append("'");
  return s + ")";
}

}  // namespace

void BindBackends(py::module_& m) {
  py::class_<Conversion>(m, "Conversion", R"doc(A polytope in both representations, with their incidence.

What every conversion and every wrench-polytope routine returns. Check
`status` (or `succeeded`) before using the representations.
)doc")
      .def_property_readonly(
          "status", [](const Conversion& c) { return std::string(ToString(c.status)); },
          "str: \"ok\", \"unbounded\", \"empty\", \"verification failed\", \"numerical failure\" or \"unsupported\"")
      .def_property_readonly("succeeded", &Conversion::succeeded,
                             "bool: both representations are there (status \"ok\" or \"unbounded\")")
      .def_readonly("h_rep", &Conversion::h_rep, "HPolytope or None: the irredundant H-representation")
      .def_readonly("v_rep", &Conversion::v_rep,
                    "VPolytope or None: the vertices (and rays), as columns (None unless asked for or converted)")
      .def_property_readonly(
          "facet_vertices", [](const Conversion& c) { return c.incidence.facet_vertices; },
          "list of lists of int: for each row of h_rep.A, the columns of v_rep.vertices on it")
      .def_property_readonly("dimension", &Conversion::dimension, "int: the affine dimension of the set")
      .def_property_readonly(
          "backend", [](const Conversion& c) { return c.diagnostics.backend; }, "str: the backend that answered")
      .def_property_readonly(
          "exact_fallback", [](const Conversion& c) { return c.diagnostics.exact_fallback; },
          "bool: whether exact arithmetic had to decide")
      .def_property_readonly(
          "message", [](const Conversion& c) { return c.diagnostics.message; },
          "str: why, when the status is not \"ok\" (empty otherwise)")
      .def("__repr__", &ConversionRepr);
  m.def("known_backends", &KnownBackends, R"doc(The names a `backend` argument accepts.

Returns
-------
list of str
)doc");
  m.def(
      "to_h_representation",
      [](const VPolytope& P, const std::string& backend) { return ToHRepresentation(P, *MakeBackend(backend)); },
      "polytope"_a, "backend"_a = "dd",
      Doc(R"doc(The facets of conv(vertices) + cone(rays).

Parameters
----------
polytope : VPolytope
    The set.
{backend}

Returns
-------
Conversion
    Irredundant facets (h_rep), the vertices kept (v_rep), the incidence.
)doc")
          .c_str());
  m.def(
      "to_v_representation",
      [](const HPolytope& P, const std::string& backend) { return ToVRepresentation(P, *MakeBackend(backend)); },
      "polytope"_a, "backend"_a = "dd",
      Doc(R"doc(The vertices (and rays) of {x : A x <= b, C x = d}.

Parameters
----------
polytope : HPolytope
    The set.
{backend}

Returns
-------
Conversion
    Vertices and rays (v_rep), the irredundant rows (h_rep), the incidence.
)doc")
          .c_str());
}

}  // namespace actpoly::python
