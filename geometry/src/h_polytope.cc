#include "actpoly/geometry/h_polytope.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/linear_program.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

// Divides each row of M and its right-hand side by the row's 2-norm, rows
// a block at a time: the norms accumulated column by column — the same
// squares summed in the same order as a row's norm(), so the same bits —
// and the divisions column by column, both across the block's rows.
void NormaliseRows(std::string_view name, Eigen::MatrixXd& M, Eigen::VectorXd& rhs) {
  constexpr Eigen::Index kBlock = 16;
  std::array<double, kBlock> norm;
  for (Eigen::Index first = 0; first < M.rows(); first += kBlock) {
    const Eigen::Index count = std::min(kBlock, M.rows() - first);
    for (Eigen::Index t = 0; t < count; ++t) norm[t] = 0.0;
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      const double* column = M.col(j).data() + first;
      for (Eigen::Index t = 0; t < count; ++t) norm[t] += column[t] * column[t];
    }
    for (Eigen::Index t = 0; t < count; ++t) {
      norm[t] = std::sqrt(norm[t]);
      if (norm[t] > 0.0) continue;
      std::ostringstream message;
      message << name << " row " << first + t << " is zero: a zero row carries no half-space";
      throw std::invalid_argument(message.str());
    }
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      double* column = M.col(j).data() + first;
      for (Eigen::Index t = 0; t < count; ++t) column[t] /= norm[t];
    }
    for (Eigen::Index t = 0; t < count; ++t) rhs[first + t] /= norm[t];
  }
}

}  // namespace

HPolytope::HPolytope(Eigen::MatrixXd A, Eigen::VectorXd b)
    : HPolytope(std::move(A), std::move(b), Eigen::MatrixXd(), Eigen::VectorXd()) {}

HPolytope::HPolytope(Eigen::MatrixXd A, Eigen::VectorXd b, Eigen::MatrixXd C, Eigen::VectorXd d)
    : ConvexSet(static_cast<int>(A.cols())), A_(std::move(A)), b_(std::move(b)), C_(std::move(C)), d_(std::move(d)) {
  if (C_.size() == 0 && C_.rows() == 0) C_.resize(0, A_.cols());  // no equalities
  internal::CheckSize("b", b_.rows(), b_.cols(), A_.rows(), 1);
  internal::CheckSize("C", C_.rows(), C_.cols(), -1, A_.cols());
  internal::CheckSize("d", d_.rows(), d_.cols(), C_.rows(), 1);
  internal::CheckFinite("A", A_);
  internal::CheckFinite("b", b_);
  internal::CheckFinite("C", C_);
  internal::CheckFinite("d", d_);
  NormaliseRows("A", A_, b_);
  NormaliseRows("C", C_, d_);
}

HPolytope::HPolytope(UnitRows, Eigen::MatrixXd A, Eigen::VectorXd b, Eigen::MatrixXd C, Eigen::VectorXd d)
    : ConvexSet(static_cast<int>(A.cols())), A_(std::move(A)), b_(std::move(b)), C_(std::move(C)), d_(std::move(d)) {}

HPolytope HPolytope::MakeBox(const Eigen::Ref<const Eigen::VectorXd>& lower,
                             const Eigen::Ref<const Eigen::VectorXd>& upper) {
  internal::CheckSize("upper", upper.rows(), upper.cols(), lower.rows(), 1);
  internal::CheckFinite("lower", lower);
  internal::CheckFinite("upper", upper);
  const Eigen::Index n = lower.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lower(i) > upper(i)) {
      std::ostringstream message;
      message << "box lower(" << i << ") = " << lower(i) << " > upper(" << i << ") = " << upper(i);
      throw std::invalid_argument(message.str());
    }
  }
  Eigen::MatrixXd A(2 * n, n);
  A << Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b(2 * n);
  b << upper, -lower;
  return HPolytope(A, b);
}

HPolytope HPolytope::MakeEmpty(int ambient_dimension) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2, ambient_dimension);
  if (ambient_dimension >= 1) {
    A(0, 0) = 1.0;
    A(1, 0) = -1.0;
  }
  return HPolytope(A, Eigen::Vector2d(-1.0, -1.0));
}

bool HPolytope::DoContains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const {
  // Rows in blocks on the stack: no allocation, and a point outside stops at
  // the first block with a violated row.
  constexpr Eigen::Index kBlock = 64;
  Eigen::Matrix<double, kBlock, 1> slack;
  for (Eigen::Index start = 0; start < A_.rows(); start += kBlock) {
    const Eigen::Index n = std::min(kBlock, A_.rows() - start);
    slack.head(n).noalias() = A_.middleRows(start, n) * x;
    if ((slack.head(n) - b_.segment(start, n)).maxCoeff() > tol) return false;
  }
  if (C_.rows() > 0 && (C_ * x - d_).cwiseAbs().maxCoeff() > tol) return false;
  return true;
}

SupportResult HPolytope::DoSupport(const Eigen::Ref<const Eigen::VectorXd>& u) const {
  const LinearProgramResult lp = SolveLinearProgram(u, A_, b_, C_, d_, kRelativeLpTolerance);
  SupportResult result;
  switch (lp.status) {
    case LpStatus::kOptimal:
      result.status = SupportStatus::kFinite;
      result.value = lp.value;
      result.point = lp.x;
      break;
    case LpStatus::kUnbounded:
      result.status = SupportStatus::kUnbounded;
      break;
    case LpStatus::kInfeasible:
      result.status = SupportStatus::kEmpty;
      break;
    case LpStatus::kIterationLimit:
      result.status = SupportStatus::kFailed;
      break;
  }
  return result;
}

bool HPolytope::DoIsEmpty() const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(ambient_dimension());
  return SolveLinearProgram(zero, A_, b_, C_, d_, kRelativeLpTolerance).status == LpStatus::kInfeasible;
}

bool HPolytope::DoIsBounded() const {
  if (DoIsEmpty()) return true;
  // P is bounded iff its recession cone { y : A y ≤ 0, C y = 0 } is {0}: no
  // coordinate of a y in that cone, boxed to [-1, 1], can be nonzero.
  const int n = ambient_dimension();
  Eigen::MatrixXd A(A_.rows() + 2 * n, n);
  A << A_, Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b(A.rows());
  b << Eigen::VectorXd::Zero(A_.rows()), Eigen::VectorXd::Ones(2 * n);
  const Eigen::VectorXd zero_d = Eigen::VectorXd::Zero(C_.rows());
  for (int i = 0; i < n; ++i) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::VectorXd c = sign * Eigen::VectorXd::Unit(n, i);
      const LinearProgramResult lp = SolveLinearProgram(c, A, b, C_, zero_d, kRelativeLpTolerance);
      if (lp.status == LpStatus::kOptimal && lp.value > kRelativeLpTolerance) return false;
    }
  }
  return true;
}

}  // namespace actpoly
