#include <Eigen/QR>
#include <array>
#include <cmath>
#include <unordered_set>
#include <vector>

#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/tolerances.h"
#include "face_key.h"
#include "linear_hull.h"

namespace actpoly::internal {
namespace {

using minkowski::Mask;
using minkowski::Span;
using minkowski::SpanBasis;
using minkowski::Vec6;

// Calls visit(n, subset) with the unit normal n (its first k entries; the
// rest are zero) of the span of every (k−1)-subset of the columns of
// `padded` (k ≤ 6 rows of coordinates, zeros below) that has rank k − 1. Depth first over the subsets in lexicographic
// order, keeping at depth t an orthonormal basis Q_t (the first k − t
// columns) of the orthogonal complement of the t chosen columns: a column g
// with coordinates p = Q_tᵀg enters by a Householder reflection that maps p
// onto its first axis, whose other columns form Q_{t+1}. A column with
// ‖p‖ ≤ tol‖g‖ adds no rank, and every subset through it is skipped at
// once. At depth k − 1 the single column of Q is the normal.
template <typename Visit>
void ForEachHyperplane(const Eigen::Matrix<double, 6, Eigen::Dynamic>& padded, int k, const Eigen::VectorXd& lengths,
                       Visit&& visit) {
  const int m = static_cast<int>(padded.cols());
  std::array<Eigen::Matrix<double, 6, 6>, 7> Q;
  for (Eigen::Matrix<double, 6, 6>& q : Q) q.setZero();
  Q[0].topLeftCorner(k, k).setIdentity();
  auto descend = [&](auto&& self, int depth, int first, Mask chosen) -> void {
    if (depth == k - 1) {
      visit(Vec6(Q[depth].col(0)), chosen);
      return;
    }
    const int width = k - depth;
    // Leave enough columns after this one to fill the subset.
    for (int j = first; j <= m - (k - 1 - depth); ++j) {
      Vec6 p = Vec6::Zero();
      for (int c = 0; c < width; ++c) p[c] = Q[depth].col(c).dot(padded.col(j));
      const double norm = p.norm();
      if (norm <= kRelativeRankTolerance * lengths[j]) continue;
      // v = p + sign(p₀)‖p‖e₀; Q H = Q − 2 (Q v) vᵀ / vᵀv; drop column 0.
      Vec6 v = p;
      v[0] += p[0] >= 0.0 ? norm : -norm;
      Vec6 Qv = Vec6::Zero();
      for (int c = 0; c < width; ++c) Qv += v[c] * Q[depth].col(c);
      const double scale = 2.0 / v.squaredNorm();
      for (int c = 1; c < width; ++c) Q[depth + 1].col(c - 1) = Q[depth].col(c) - (scale * v[c]) * Qv;
      self(self, depth + 1, j + 1, chosen | Mask{1} << j);
    }
  };
  descend(descend, 0, 0, 0);
}

}  // namespace

Conversion ZonotopeHRepresentation(const Eigen::MatrixXd& generators, const Eigen::VectorXd& center) {
  ACTPOLY_DEMAND(generators.rows() == 6 && center.size() == 6 && generators.cols() <= 64);
  Conversion out;
  out.diagnostics.backend = "zonotope";
  const SpanBasis hull = Span(generators, 6);
  const int k = hull.rank;
  const Eigen::Index m = generators.cols();
  const Eigen::MatrixXd basis = hull.Q.leftCols(k);
  const Eigen::MatrixXd W = basis.transpose() * generators;
  const Eigen::VectorXd lengths = W.colwise().norm();
  // The generators in a 6-row copy padded with zeros below row k, so that
  // normals (Vec6, zero below row k) need no heap.
  Eigen::Matrix<double, 6, Eigen::Dynamic> padded = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, m);
  padded.topRows(k) = W;
  std::vector<Vec6> normals;
  std::unordered_set<Mask> seen;
  normals.reserve(256);
  seen.reserve(1024);
  // A hyperplane is keyed by the generators it contains (the subset that
  // spans it, and any other within tolerance).
  auto consider = [&](const Vec6& n, Mask subset) {
    Mask in_plane = subset;
    for (Eigen::Index j = 0; j < m; ++j) {
      if ((subset >> j & 1) == 0 && std::abs(n.dot(padded.col(j))) <= kRelativeIncidenceTolerance * lengths[j]) {
        in_plane |= Mask{1} << j;
      }
    }
    if (seen.insert(in_plane).second) normals.push_back(n);
  };
  if (k == 1) {
    consider(Vec6::Unit(0), 0);
  } else if (k > 1) {
    ForEachHyperplane(padded, k, lengths, consider);
  }
  // Facet pair f: ±aᵀx ≤ ±aᵀc + Σ_j |nᵀw_j|, a = basis n.
  const Eigen::Index count = static_cast<Eigen::Index>(normals.size());
  Eigen::MatrixXd N(k, count);
  for (Eigen::Index f = 0; f < count; ++f) N.col(f) = normals[f].head(k);
  const Eigen::MatrixXd normals_W = basis * N;
  const Eigen::VectorXd reach = (N.transpose() * W).cwiseAbs().rowwise().sum();
  const Eigen::VectorXd offset = normals_W.transpose() * center;
  Eigen::MatrixXd A(2 * count, 6);
  Eigen::VectorXd b(2 * count);
  for (Eigen::Index f = 0; f < count; ++f) {
    A.row(2 * f) = normals_W.col(f).transpose();
    b[2 * f] = offset[f] + reach[f];
    A.row(2 * f + 1) = -normals_W.col(f).transpose();
    b[2 * f + 1] = -offset[f] + reach[f];
  }
  const Eigen::MatrixXd C = hull.Q.rightCols(6 - k).transpose();
  const Eigen::VectorXd d = C * center;
  out.h_rep = HPolytope(std::move(A), std::move(b), C, d);
  out.status = ConversionStatus::kOk;
  return out;
}

}  // namespace actpoly::internal
