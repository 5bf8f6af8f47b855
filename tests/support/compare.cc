#include "compare.h"

#include <algorithm>

#include "cases.h"

namespace actpoly::testing {
namespace {

// Every column of X is within tol of a column of Y.
bool Covered(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, double tol) {
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    bool found = false;
    for (Eigen::Index j = 0; j < Y.cols() && !found; ++j) found = (X.col(i) - Y.col(j)).norm() <= tol;
    if (!found) return false;
  }
  return true;
}

}  // namespace

bool SameColumnSet(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, double tol) {
  return X.rows() == Y.rows() && X.cols() == Y.cols() && Covered(X, Y, tol) && Covered(Y, X, tol);
}

bool SameSupport(const ConvexSet& P, const ConvexSet& Q, int directions, unsigned seed, double tol) {
  if (P.ambient_dimension() != Q.ambient_dimension()) return false;
  RandomDirections draw(seed);
  for (int trial = 0; trial < directions; ++trial) {
    const Eigen::VectorXd u = draw.Next(P.ambient_dimension());
    const SupportResult p = P.Support(u);
    const SupportResult q = Q.Support(u);
    if (p.status != q.status) return false;
    const double scale = std::max({1.0, std::abs(p.value), std::abs(q.value)});
    if (p.status == SupportStatus::kFinite && std::abs(p.value - q.value) > tol * scale) return false;
  }
  return true;
}

bool SameFacets(const HPolytope& P, const HPolytope& Q, double tol) {
  if (P.num_equalities() != Q.num_equalities()) return false;
  Eigen::MatrixXd rows_p(P.ambient_dimension() + 1, P.num_inequalities());
  rows_p << P.A().transpose(), P.b().transpose();
  Eigen::MatrixXd rows_q(Q.ambient_dimension() + 1, Q.num_inequalities());
  rows_q << Q.A().transpose(), Q.b().transpose();
  return SameColumnSet(rows_p, rows_q, tol);
}

}  // namespace actpoly::testing
