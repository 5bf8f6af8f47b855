// Arguments a Python user writes in more than one way: feet, contacts, points.

#include <stdexcept>

#include "actpoly/wrench/stance.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

Eigen::Vector3d FootPosition(const std::string& leg, const py::handle& position) {
  const Eigen::VectorXd p = py::cast<Eigen::VectorXd>(position);
  if (p.size() != 3 || !p.allFinite()) {
    throw std::invalid_argument("feet['" + leg + "'] must be 3 finite numbers (x, y, z in m), got " +
                                std::string(py::str(position)));
  }
  return p;
}

}  // namespace

std::vector<std::pair<std::string, Eigen::Vector3d>> FeetArgument(const py::handle& feet) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> list;
  if (py::isinstance<py::dict>(feet)) {
    for (const auto& [leg, position] : py::reinterpret_borrow<py::dict>(feet)) {
      list.emplace_back(py::cast<std::string>(leg), FootPosition(py::cast<std::string>(leg), position));
    }
    return list;
  }
  if (!py::isinstance<py::sequence>(feet) || py::isinstance<py::str>(feet)) {
    throw py::type_error("feet must be a dict {leg: [x, y, z]} or a list of (leg, [x, y, z]) pairs, got " +
                         std::string(py::str(py::type::of(feet).attr("__name__"))));
  }
  for (const py::handle& item : py::reinterpret_borrow<py::sequence>(feet)) {
    if (!py::isinstance<py::sequence>(item) || py::isinstance<py::str>(item) || py::len(item) != 2) {
      throw std::invalid_argument("feet: each entry must be a (leg, [x, y, z]) pair, got " +
                                  std::string(py::str(item)));
    }
    const auto leg = py::cast<std::string>(item[py::int_(0)]);
    list.emplace_back(leg, FootPosition(leg, item[py::int_(1)]));
  }
  return list;
}

int ContactArgument(const Stance& stance, const py::handle& contact) {
  const auto& contacts = stance.contacts();
  if (py::isinstance<py::str>(contact)) {
    const auto name = py::cast<std::string>(contact);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (contacts[i].name == name) return static_cast<int>(i);
    }
  } else if (py::isinstance<py::int_>(contact)) {
    const auto i = py::cast<long>(contact);
    if (i >= 0 && i < static_cast<long>(contacts.size())) return static_cast<int>(i);
  } else {
    throw py::type_error("contact must be a leg name or an index, got " +
                         std::string(py::str(py::type::of(contact).attr("__name__"))));
  }
  std::string names;
  for (const auto& c : contacts) names.append(names.empty() ? "" : ", ").append(c.name);
  throw std::invalid_argument("contact " + std::string(py::repr(contact)) + ": the stance has " + names);
}

Eigen::MatrixXd ColumnsArgument(const Eigen::MatrixXd& points, Eigen::Index rows, const std::string& name) {
  if (points.rows() == rows) return points;
  if (points.cols() == rows) return points.transpose();
  throw std::invalid_argument(name + " must be " + std::to_string(rows) + " x n (points as columns), got " +
                              std::to_string(points.rows()) + " x " + std::to_string(points.cols()));
}

py::array_t<bool> BoolArray(const std::vector<bool>& values) {
  py::array_t<bool> array(static_cast<py::ssize_t>(values.size()));
  auto out = array.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) out(static_cast<py::ssize_t>(i)) = values[i];
  return array;
}

}  // namespace actpoly::python
