#pragma once

// The small linear algebra of the walk: fixed-size Gram–Schmidt (the snaps
// of facet and ridge normals), a basis vector of a SpanCounter, and the
// linear hull of a sum's directions.

#include <Eigen/Core>
#include <Eigen/QR>

#include "actpoly/geometry/internal/span_counter.h"
#include "actpoly/geometry/tolerances.h"
#include "face_key.h"

namespace actpoly::internal::minkowski {

/** Removes from u its part in the span of M's columns, which must be
 * independent: false when a column adds less than kRelativeRankTolerance of
 * its length to the span of those before it. Gram–Schmidt as in
 * SpanCounter (a column much cancelled goes through twice), in fixed-size
 * vectors that stay in registers: SpanCounter's general loops cost twice as
 * much, and every product facet of a walk is snapped here. */
inline bool OrthogonaliseAgainst(const Columns6& M, Vec6& u) {
  const int n = static_cast<int>(M.cols());
  Eigen::Matrix<double, 6, 6> Q;
  for (int q = 0; q < n; ++q) {
    Vec6 w = M.col(q);
    const double length = w.norm();
    for (int p = 0; p < q; ++p) w -= Q.col(p).dot(w) * Q.col(p);
    double residual = w.norm();
    if (!(residual > kRelativeRankTolerance * length)) return false;
    if (residual < 0.5 * length) {
      // Much of the column was cancelled: once more, as SpanCounter does.
      for (int p = 0; p < q; ++p) w -= Q.col(p).dot(w) * Q.col(p);
      residual = w.norm();
    }
    Q.col(q) = w / residual;
  }
  for (int q = 0; q < n; ++q) u -= Q.col(q).dot(u) * Q.col(q);
  return true;
}

/** The q-th basis vector of a span of R^dimension (dimension ≤ 6),
 * zero-padded. */
inline Vec6 BasisVector(const SpanCounter& span, int q, int dimension) {
  Vec6 v = Vec6::Zero();
  v.head(dimension) = Eigen::Map<const Eigen::VectorXd>(span.basis_vector(q), dimension);
  return v;
}

/** An orthogonal Q whose first `rank` columns span the columns of D. */
struct SpanBasis {
  int rank = 0;
  Eigen::MatrixXd Q;
};

inline SpanBasis Span(const Eigen::MatrixXd& D, int ambient) {
  if (D.cols() == 0) return {0, Eigen::MatrixXd::Identity(ambient, ambient)};
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(D);
  qr.setThreshold(kRelativeRankTolerance);
  return {static_cast<int>(qr.rank()), qr.householderQ()};
}

}  // namespace actpoly::internal::minkowski
