#pragma once

// The pieces of the `actpoly._actpoly` extension, one per part of the
// library; module.cc calls them in dependency order. Docstrings are numpy
// style (Parameters, Returns); python/tests/test_docstrings.py holds every
// public name to that.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace actpoly {
class Stance;
}

namespace actpoly::python {

namespace py = pybind11;
using namespace pybind11::literals;

/** Feet as the user names them: {"LF": [x, y, z], …} or [("LF", [x, y, z]), …].
 * @throws py::type_error for another container, std::invalid_argument for a
 * position that is not 3 finite numbers (naming the leg). */
std::vector<std::pair<std::string, Eigen::Vector3d>> FeetArgument(const py::handle& feet);

/** The contact of `stance` named by `contact` (its name, or its index).
 * @throws std::invalid_argument naming the contacts there are. */
int ContactArgument(const Stance& stance, const py::handle& contact);

/** `points` as columns of `rows` entries: rows × n as given, or n × rows
 * transposed when that is the only reading (n ≠ rows).
 * @throws std::invalid_argument naming `name` and the shape. */
Eigen::MatrixXd ColumnsArgument(const Eigen::MatrixXd& points, Eigen::Index rows, const std::string& name);

/** `text` with each line "{name}" replaced by the shared parameter's
 * description (shared_docs.cc): the words of a parameter many calls take.
 * @throws std::logic_error for a name that is not there. */
std::string Doc(std::string_view text);

/** A numpy bool array of `values`. */
py::array_t<bool> BoolArray(const std::vector<bool>& values);

void BindGeometry(py::module_& m);
void BindBackends(py::module_& m);
void BindLegs(py::module_& m);
void BindStance(py::module_& m);
void BindWrench(py::module_& m);
void BindFeasibility(py::module_& m);
void BindRegions(py::module_& m);
void BindMotion(py::module_& m);
void BindScenario(py::module_& m);
void BindPlot(py::module_& m);
void BindBatch(py::module_& m);

}  // namespace actpoly::python
