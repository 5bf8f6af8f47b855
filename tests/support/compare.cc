#include "compare.h"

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

bool SameFacets(const HPolytope& P, const HPolytope& Q, double tol) {
  if (P.num_equalities() != Q.num_equalities()) return false;
  Eigen::MatrixXd rows_p(P.ambient_dimension() + 1, P.num_inequalities());
  rows_p << P.A().transpose(), P.b().transpose();
  Eigen::MatrixXd rows_q(Q.ambient_dimension() + 1, Q.num_inequalities());
  rows_q << Q.A().transpose(), Q.b().transpose();
  return SameColumnSet(rows_p, rows_q, tol);
}

}  // namespace actpoly::testing
