#include "actpoly/geometry/operations.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {

VPolytope AffineImage(const VPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& M,
                      const Eigen::Ref<const Eigen::VectorXd>& t) {
  internal::CheckSize("M", M.rows(), M.cols(), -1, P.ambient_dimension());
  internal::CheckSize("t", t.rows(), t.cols(), M.rows(), 1);
  internal::CheckFinite("M", M);
  internal::CheckFinite("t", t);
  if (P.IsEmpty()) return VPolytope::MakeEmpty(static_cast<int>(M.rows()));
  const Eigen::MatrixXd vertices = (M * P.vertices()).colwise() + t;
  const Eigen::MatrixXd mapped_rays = M * P.rays();
  std::vector<Eigen::Index> kept;
  const double zero = kRelativeRankTolerance * std::max(1.0, M.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < mapped_rays.cols(); ++j) {
    if (mapped_rays.col(j).norm() > zero) kept.push_back(j);
  }
  return VPolytope(vertices, mapped_rays(Eigen::all, kept));
}

HPolytope AffinePreimage(const HPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& M,
                         const Eigen::Ref<const Eigen::VectorXd>& t) {
  internal::CheckSize("M", M.rows(), M.cols(), P.ambient_dimension(), -1);
  internal::CheckSize("t", t.rows(), t.cols(), M.rows(), 1);
  internal::CheckFinite("M", M);
  internal::CheckFinite("t", t);
  const int dim = static_cast<int>(M.cols());
  const double zero = kRelativeRankTolerance * std::max(1.0, M.cwiseAbs().maxCoeff());
  const double slack = kRelativeIncidenceTolerance * DataScale(P.b());

  // Rows that M maps to zero read 0 ≤ rhs (or 0 = rhs): always true, dropped,
  // or never true, and then the preimage is empty.
  auto keep_rows = [&](const Eigen::MatrixXd& rows, const Eigen::VectorXd& rhs, bool equality,
                       std::vector<Eigen::Index>& kept) {
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
      if (rows.row(i).norm() > zero) {
        kept.push_back(i);
      } else if (equality ? std::abs(rhs(i)) > slack : rhs(i) < -slack) {
        return false;
      }
    }
    return true;
  };
  const Eigen::MatrixXd AM = P.A() * M;
  const Eigen::VectorXd b = P.b() - P.A() * t;
  const Eigen::MatrixXd CM = P.C() * M;
  const Eigen::VectorXd d = P.d() - P.C() * t;
  std::vector<Eigen::Index> kept_inequalities;
  std::vector<Eigen::Index> kept_equalities;
  if (!keep_rows(AM, b, false, kept_inequalities) || !keep_rows(CM, d, true, kept_equalities)) {
    return HPolytope::MakeEmpty(dim);
  }
  return HPolytope(AM(kept_inequalities, Eigen::all), b(kept_inequalities), CM(kept_equalities, Eigen::all),
                   d(kept_equalities));
}

HPolytope Intersection(const HPolytope& P, const HPolytope& Q) {
  if (P.ambient_dimension() != Q.ambient_dimension()) {
    throw std::invalid_argument("Intersection: ambient dimensions differ, P is in R^" +
                                std::to_string(P.ambient_dimension()) + " and Q in R^" +
                                std::to_string(Q.ambient_dimension()));
  }
  Eigen::MatrixXd A(P.num_inequalities() + Q.num_inequalities(), P.ambient_dimension());
  A << P.A(), Q.A();
  Eigen::VectorXd b(A.rows());
  b << P.b(), Q.b();
  Eigen::MatrixXd C(P.num_equalities() + Q.num_equalities(), P.ambient_dimension());
  C << P.C(), Q.C();
  Eigen::VectorXd d(C.rows());
  d << P.d(), Q.d();
  return HPolytope(HPolytope::UnitRows{}, std::move(A), std::move(b), std::move(C), std::move(d));
}

namespace {

// [X 0; 0 Y] for blocks with the given column counts.
Eigen::MatrixXd BlockDiagonal(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(X.rows() + Y.rows(), X.cols() + Y.cols());
  M.topLeftCorner(X.rows(), X.cols()) = X;
  M.bottomRightCorner(Y.rows(), Y.cols()) = Y;
  return M;
}

Eigen::VectorXd Stack(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  Eigen::VectorXd s(x.rows() + y.rows());
  s << x, y;
  return s;
}

}  // namespace

HPolytope CartesianProduct(const HPolytope& P, const HPolytope& Q) {
  return HPolytope(BlockDiagonal(P.A(), Q.A()), Stack(P.b(), Q.b()), BlockDiagonal(P.C(), Q.C()), Stack(P.d(), Q.d()));
}

VPolytope CartesianProduct(const VPolytope& P, const VPolytope& Q) {
  const int dim = P.ambient_dimension() + Q.ambient_dimension();
  if (P.IsEmpty() || Q.IsEmpty()) return VPolytope::MakeEmpty(dim);
  Eigen::MatrixXd vertices(dim, P.num_vertices() * Q.num_vertices());
  Eigen::Index column = 0;
  for (Eigen::Index i = 0; i < P.num_vertices(); ++i) {
    for (Eigen::Index j = 0; j < Q.num_vertices(); ++j) {
      vertices.col(column++) << P.vertices().col(i), Q.vertices().col(j);
    }
  }
  return VPolytope(vertices, BlockDiagonal(P.rays(), Q.rays()));
}

}  // namespace actpoly
