#include "actpoly/wrench/margin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/operations.h"

namespace actpoly {
namespace {

void CheckSixDimensional(const HPolytope& P) {
  if (P.ambient_dimension() != 6) {
    throw std::invalid_argument("a wrench polytope lives in R^6, not R^" + std::to_string(P.ambient_dimension()));
  }
}

}  // namespace

std::vector<bool> ContainsBatch(const HPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& W, double tol) {
  internal::CheckSize("W", W.rows(), W.cols(), P.ambient_dimension(), -1);
  internal::CheckTolerance("tol", tol);
  std::vector<bool> inside(W.cols(), true);
  // In blocks of wrenches, so that the slack matrix stays in cache and is
  // allocated once.
  constexpr Eigen::Index kBlock = 32;
  Eigen::MatrixXd slack(P.num_inequalities(), kBlock), residual(P.num_equalities(), kBlock);
  for (Eigen::Index start = 0; start < W.cols(); start += kBlock) {
    const Eigen::Index n = std::min(kBlock, W.cols() - start);
    if (P.num_inequalities() > 0) {
      slack.leftCols(n).noalias() = P.A() * W.middleCols(start, n);
      for (Eigen::Index j = 0; j < n; ++j) inside[start + j] = (slack.col(j) - P.b()).maxCoeff() <= tol;
    }
    if (P.num_equalities() > 0) {
      residual.leftCols(n).noalias() = P.C() * W.middleCols(start, n);
      for (Eigen::Index j = 0; j < n; ++j) {
        inside[start + j] = inside[start + j] && (residual.col(j) - P.d()).cwiseAbs().maxCoeff() <= tol;
      }
    }
  }
  return inside;
}

WrenchMargin Margin(const HPolytope& P, const Wrench& w, double characteristic_length, double tol) {
  CheckSixDimensional(P);
  if (!std::isfinite(characteristic_length) || characteristic_length <= 0.0) {
    std::ostringstream message;
    message << "characteristic_length = " << characteristic_length << " m must be finite and positive";
    throw std::invalid_argument(message.str());
  }
  internal::CheckFinite("w", w);
  WrenchMargin result;
  result.characteristic_length = characteristic_length;
  if (P.num_equalities() > 0 && (P.C() * w - P.d()).cwiseAbs().maxCoeff() > tol) {
    result.margin = -std::numeric_limits<double>::infinity();
    return result;
  }
  // In the scaled coordinates w' = [f ; m/L] a row a·w ≤ b reads
  // [a_f ; L a_m]·w' ≤ b: its distance divides by that row's length.
  const Eigen::VectorXd lengths = (P.A().leftCols<3>().rowwise().squaredNorm() +
                                   characteristic_length * characteristic_length *
                                       P.A().rightCols<3>().rowwise().squaredNorm())
                                      .cwiseSqrt();
  const Eigen::VectorXd distances = (P.b() - P.A() * w).cwiseQuotient(lengths);
  result.margin = std::numeric_limits<double>::infinity();
  if (distances.size() > 0) {
    Eigen::Index row = 0;
    result.margin = distances.minCoeff(&row);
    result.closest_facet = static_cast<int>(row);
  }
  return result;
}

double MaxScaling(const HPolytope& P, const Wrench& d, double tol) {
  CheckSixDimensional(P);
  internal::CheckFinite("d", d);
  const Wrench zero = Wrench::Zero();
  if (!P.Contains(zero, tol)) return -1.0;
  if (P.num_equalities() > 0 && (P.C() * d).cwiseAbs().maxCoeff() > tol) return 0.0;
  double s = std::numeric_limits<double>::infinity();
  for (int j = 0; j < P.num_inequalities(); ++j) {
    const double rate = P.A().row(j).dot(d);
    if (rate > 0.0) s = std::min(s, std::max(P.b()[j], 0.0) / rate);
  }
  return s;
}

}  // namespace actpoly
