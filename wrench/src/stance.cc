#include "actpoly/wrench/stance.h"

#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/operations.h"

namespace actpoly {

Eigen::Matrix<double, 6, 3> WrenchMap(const Eigen::Vector3d& p_WC, const Eigen::Vector3d& p_WO) {
  const Eigen::Vector3d r = p_WC - p_WO;
  Eigen::Matrix<double, 6, 3> G;
  G.topRows<3>().setIdentity();
  G.bottomRows<3>() << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return G;
}

Stance::Stance(const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO, const ConversionBackend& backend)
    : p_WO_(p_WO) {
  if (contacts.empty()) throw std::invalid_argument("a stance needs at least one contact");
  internal::CheckFinite("p_WO", p_WO);
  for (const Contact& c : contacts) {
    internal::CheckFinite("contact '" + c.name + "' position", c.p_WC);
    if (c.actuation.ambient_dimension() != 3) {
      throw std::invalid_argument("contact '" + c.name + "': the actuation polytope must be in R^3, not R^" +
                                  std::to_string(c.actuation.ambient_dimension()));
    }
    try {
      c.friction.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("contact '" + c.name + "': " + e.what());
    }
    const HPolytope cone = c.friction.ToHPolytope();
    HPolytope limits = Intersection(c.actuation, cone);
    contacts_.push_back(ContactSets{c.name, c.p_WC, c.friction, backend.ToVRepresentation(c.actuation),
                                    backend.ToVRepresentation(limits), cone, c.friction.EdgeRays(), limits});
  }
}

std::vector<std::string> Stance::EmptyContacts() const {
  std::vector<std::string> names;
  for (const ContactSets& c : contacts_) {
    if (c.feasible.status == ConversionStatus::kEmpty) names.push_back(c.name);
  }
  return names;
}

}  // namespace actpoly
