// Conversions between H- and V-representations, by backend name.

#include "bindings.h"

#include "actpoly/backends/backend.h"

namespace actpoly::python {

void BindBackends(py::module_& m) {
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
}

}  // namespace actpoly::python
