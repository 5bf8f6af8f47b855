#include <Eigen/QR>
#include <algorithm>

#include "actpoly/geometry/internal/span_counter.h"
#include "actpoly/geometry/tolerances.h"
#include "conversion_steps.h"

namespace actpoly::internal {
namespace {

bool FullColumnRank(const Eigen::MatrixXd& A) {
  SpanCounter span(static_cast<int>(A.cols()), kRelativeRankTolerance);
  for (Eigen::Index i = 0; i < A.rows() && span.rank() < A.cols(); ++i) span.Add(A.row(i));
  return span.rank() == A.cols();
}

// Whether a row that vanishes on the subspace reads 0 ≤ b with b < 0.
bool VoidRowInfeasible(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double tol) {
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    if (A.row(i).norm() <= kRelativeRankTolerance && b(i) < -tol) return true;
  }
  return false;
}

}  // namespace

PointedReduction ReduceToPointed(const HPolytope& P, double tol) {
  const int dim = P.ambient_dimension();
  PointedReduction out;
  out.L.resize(dim, 0);
  out.reduced = P.num_equalities() > 0 || !FullColumnRank(P.A());
  if (!out.reduced) return out;

  out.x0 = Eigen::VectorXd::Zero(dim);
  out.N = Eigen::MatrixXd::Identity(dim, dim);
  if (P.num_equalities() > 0) {
    out.x0 = P.C().completeOrthogonalDecomposition().solve(P.d());
    if ((P.C() * out.x0 - P.d()).cwiseAbs().maxCoeff() > tol) {
      out.empty = true;
      return out;
    }
    out.N = RowSpaceAndKernel(P.C(), kRelativeRankTolerance).second;
  }
  Eigen::MatrixXd A_z = P.A() * out.N;
  Eigen::VectorXd b_z = P.b() - P.A() * out.x0;
  if (VoidRowInfeasible(A_z, b_z, tol)) {
    out.empty = true;
    return out;
  }
  out.rows = Iota(P.num_inequalities());
  NormaliseRows(A_z, b_z, out.rows, kRelativeRankTolerance);
  // The pointed part in coordinates rather than in an orthonormal basis, so
  // that exact data stay exact: drop ℓ coordinates onto which the lines
  // project one-to-one (the pivots of Lᵀ); every line meets { x_J = 0 } in
  // one point, so the rest of the coordinates see a pointed set.
  out.L = RowSpaceAndKernel(A_z, kRelativeRankTolerance).second;
  const std::vector<int> along_lines = PivotCoordinates(out.L);
  std::vector<int> coordinates;
  for (int c = 0; c < A_z.cols(); ++c) {
    if (std::find(along_lines.begin(), along_lines.end(), c) == along_lines.end()) coordinates.push_back(c);
  }
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(A_z.cols(), A_z.cols());
  out.Q = identity(Eigen::all, coordinates);
  out.A_y = A_z(Eigen::all, coordinates);
  out.b_y = std::move(b_z);
  if (VoidRowInfeasible(out.A_y, out.b_y, tol)) {
    out.empty = true;
    return out;
  }
  NormaliseRows(out.A_y, out.b_y, out.rows, kRelativeRankTolerance);
  return out;
}

}  // namespace actpoly::internal
