#include "actpoly/geometry/affine_hull.h"

#include <Eigen/SVD>
#include <stdexcept>
#include <vector>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {

AffineHull ComputeAffineHull(const VPolytope& P, double relative_tol) {
  internal::CheckTolerance("relative_tol", relative_tol);
  if (P.IsEmpty()) throw std::invalid_argument("the affine hull of an empty set is not defined");
  const Eigen::Index dim = P.ambient_dimension();
  const Eigen::MatrixXd& V = P.vertices();
  const Eigen::MatrixXd& R = P.rays();
  const double scale = DataScale(V);
  const double threshold = relative_tol * scale;

  AffineHull hull;
  hull.point = V.col(0);
  // Differences from the first point, and the rays stretched to the data's
  // scale, so that both are measured as distances.
  Eigen::MatrixXd M(dim, V.cols() - 1 + R.cols());
  M << V.rightCols(V.cols() - 1).colwise() - hull.point, scale * R;

  std::vector<Eigen::Index> spanned;
  std::vector<Eigen::Index> normal;
  Eigen::MatrixXd U = Eigen::MatrixXd::Identity(dim, dim);
  if (M.cols() > 0) U = Eigen::JacobiSVD<Eigen::MatrixXd>(M, Eigen::ComputeFullU).matrixU();
  for (Eigen::Index i = 0; i < dim; ++i) {
    const double extent = M.cols() > 0 ? (U.col(i).transpose() * M).cwiseAbs().maxCoeff() : 0.0;
    (extent > threshold ? spanned : normal).push_back(i);
  }
  hull.basis = U(Eigen::all, spanned);
  hull.C = U(Eigen::all, normal).transpose();
  hull.d = hull.C * hull.point;
  return hull;
}

}  // namespace actpoly
