#include "actpoly/geometry/convex_set.h"

#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/validation.h"

namespace actpoly {

ConvexSet::ConvexSet(int ambient_dimension) : ambient_dimension_(ambient_dimension) {
  if (ambient_dimension < 1) {
    throw std::invalid_argument("ambient dimension = " + std::to_string(ambient_dimension) + " must be >= 1");
  }
}

bool ConvexSet::Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const {
  internal::CheckSize("x", x.rows(), 1, ambient_dimension_, 1);
  internal::CheckFinite("x", x);
  internal::CheckTolerance("tol", tol);
  return DoContains(x, tol);
}

SupportResult ConvexSet::Support(const Eigen::Ref<const Eigen::VectorXd>& u) const {
  internal::CheckSize("u", u.rows(), 1, ambient_dimension_, 1);
  internal::CheckFinite("u", u);
  return DoSupport(u);
}

}  // namespace actpoly
