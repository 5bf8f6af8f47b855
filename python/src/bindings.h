#pragma once

// The pieces of the `actpoly._actpoly` extension, one per part of the
// library; module.cc calls them in dependency order.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace actpoly::python {

namespace py = pybind11;
using namespace pybind11::literals;

void BindGeometry(py::module_& m);
void BindBackends(py::module_& m);
void BindLegs(py::module_& m);
void BindWrench(py::module_& m);
void BindFeasibility(py::module_& m);
void BindRegions(py::module_& m);
void BindMotion(py::module_& m);
void BindScenario(py::module_& m);

}  // namespace actpoly::python
