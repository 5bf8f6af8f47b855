#include "actpoly/geometry/dual_simplex.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/validation.h"

namespace actpoly {
namespace {

// Pivots smaller than this fraction of the largest candidate entry are not
// taken: they would make A_B nearly singular.
constexpr double kRelativePivotTolerance = 1e-9;

Eigen::VectorXd InverseRowNorms(const Eigen::MatrixXd& M) {
  Eigen::VectorXd inverse(M.rows());
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const double norm = M.row(i).norm();
    inverse[i] = norm > 0.0 ? 1.0 / norm : 0.0;
  }
  return inverse;
}

double MaxAbs(const Eigen::Ref<const Eigen::VectorXd>& v) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) largest = std::max(largest, std::abs(v[i]));
  }
  return largest;
}

}  // namespace

DualSimplex::DualSimplex(Eigen::MatrixXd A, Eigen::MatrixXd C, Eigen::VectorXd lower, Eigen::VectorXd upper)
    : A_(std::move(A)), C_(std::move(C)), lower_(std::move(lower)), upper_(std::move(upper)) {
  const Eigen::Index n = A_.cols();
  internal::CheckSize("C", C_.rows(), C_.cols(), -1, n);
  internal::CheckSize("lower", lower_.rows(), lower_.cols(), n, 1);
  internal::CheckSize("upper", upper_.rows(), upper_.cols(), n, 1);
  internal::CheckFinite("A", A_);
  internal::CheckFinite("C", C_);
  internal::CheckOrdered("lower", lower_, "upper", upper_);
  inv_norm_A_ = InverseRowNorms(A_);
  row_start_.push_back(0);
  for (Eigen::Index i = 0; i < A_.rows(); ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (A_(i, j) == 0.0) continue;
      column_.push_back(static_cast<int>(j));
      value_.push_back(A_(i, j));
    }
    row_start_.push_back(static_cast<int>(column_.size()));
  }
  inv_norm_C_ = InverseRowNorms(C_);
  const Eigen::Index constraints = A_.rows() + C_.rows() + 2 * n;
  in_basis_.assign(static_cast<std::size_t>(constraints), 0);
  dependent_.assign(static_cast<std::size_t>(C_.rows()), 0);
  b_.resize(A_.rows());
  d_.resize(C_.rows());
  rhs_B_.resize(n);
  B_inv_.resize(n, n);
  lambda_.resize(n);
  x_.resize(n);
  equality_residual_.resize(C_.rows());
  alpha_.resize(n);
  ratio_.resize(n);
  row_.resize(n);
  A_B_.resize(n, n);
}

// The right-hand side of a constraint in its orientation `sign`.
double DualSimplex::Rhs(int constraint, double sign) const {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  switch (KindOf(constraint)) {
    case Kind::kInequality: return b_[constraint];
    case Kind::kEquality: return sign * d_[constraint - m];
    case Kind::kUpper: return upper_[constraint - m - p];
    case Kind::kLower: return -lower_[constraint - m - p - n];
  }
  return 0.0;
}

// Whether every variable has the finite bound its objective coefficient
// pushes against, for the first basis.
bool DualSimplex::HasColdBasis(const Eigen::Ref<const Eigen::VectorXd>& c) const {
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    const bool use_upper = c[j] > 0.0 || (c[j] == 0.0 && std::isfinite(upper_[j]));
    if (!std::isfinite(use_upper ? upper_[j] : lower_[j])) return false;
  }
  return true;
}

// Every variable at the bound its objective coefficient pushes against:
// A_B = diag(±1), λ = |c|.
void DualSimplex::ColdBasis(const Eigen::Ref<const Eigen::VectorXd>& c) {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  basis_.assign(static_cast<std::size_t>(n), -1);
  sign_.assign(static_cast<std::size_t>(n), 1.0);
  std::fill(in_basis_.begin(), in_basis_.end(), 0);
  B_inv_.setZero();
  for (int j = 0; j < n; ++j) {
    const bool use_upper = c[j] > 0.0 || (c[j] == 0.0 && std::isfinite(upper_[j]));
    basis_[j] = use_upper ? m + p + j : m + p + n + j;
    in_basis_[basis_[j]] = 1;
    B_inv_(j, j) = use_upper ? 1.0 : -1.0;
    lambda_[j] = std::abs(c[j]);
  }
  pivots_since_refactor_ = 0;
}

// A_B⁻¹ from scratch; false when A_B has become singular.
bool DualSimplex::Refactor() {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  A_B_.setZero();
  for (int k = 0; k < n; ++k) {
    const int r = basis_[k];
    switch (KindOf(r)) {
      case Kind::kInequality: A_B_.row(k) = A_.row(r); break;
      case Kind::kEquality: A_B_.row(k) = sign_[k] * C_.row(r - m); break;
      case Kind::kUpper: A_B_(k, r - m - p) = 1.0; break;
      case Kind::kLower: A_B_(k, r - m - p - n) = -1.0; break;
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A_B_);
  if (!(std::abs(lu.determinant()) > 0.0)) return false;
  B_inv_ = lu.inverse();
  pivots_since_refactor_ = 0;
  return B_inv_.allFinite();
}

// Row `entering` (oriented by `sign`, multiplier θ) replaces basic row
// `leaving`: λ ← λ − θα, λ_leaving ← θ, and A_B⁻¹ by Sherman–Morrison (the
// columns of A_B⁻¹ are indexed like the basis).
void DualSimplex::Pivot(int leaving, int entering, double sign, double theta) {
  lambda_ -= theta * alpha_;
  lambda_[leaving] = theta;
  const double pivot = alpha_[leaving];
  row_ = B_inv_.col(leaving) / pivot;
  B_inv_.noalias() -= row_ * alpha_.transpose();
  B_inv_.col(leaving) = row_;
  in_basis_[basis_[leaving]] = 0;
  in_basis_[entering] = 1;
  basis_[leaving] = entering;
  sign_[leaving] = sign;
  rhs_B_[leaving] = Rhs(entering, sign);
  ++pivots_since_refactor_;
}

// The general simplex on the same problem, the finite bounds as rows.
LinearProgramResult DualSimplex::SolveWithoutBasis(const Eigen::Ref<const Eigen::VectorXd>& c, double tol) {
  basis_.clear();
  const Eigen::Index n = A_.cols();
  std::vector<Eigen::Index> upper, lower;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (std::isfinite(upper_[j])) upper.push_back(j);
    if (std::isfinite(lower_[j])) lower.push_back(j);
  }
  const Eigen::Index bounds = static_cast<Eigen::Index>(upper.size() + lower.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(A_.rows() + bounds, n);
  Eigen::VectorXd b(A_.rows() + bounds);
  A.topRows(A_.rows()) = A_;
  b.head(A_.rows()) = b_;
  Eigen::Index row = A_.rows();
  for (const Eigen::Index j : upper) {
    A(row, j) = 1.0;
    b[row++] = upper_[j];
  }
  for (const Eigen::Index j : lower) {
    A(row, j) = -1.0;
    b[row++] = -lower_[j];
  }
  return SolveLinearProgram(c, A, b, C_, d_, tol);
}

LinearProgramResult DualSimplex::Maximise(const Eigen::Ref<const Eigen::VectorXd>& c,
                                          const Eigen::Ref<const Eigen::VectorXd>& b,
                                          const Eigen::Ref<const Eigen::VectorXd>& d, double tol) {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  internal::CheckSize("c", c.rows(), c.cols(), n, 1);
  internal::CheckSize("b", b.rows(), b.cols(), m, 1);
  internal::CheckSize("d", d.rows(), d.cols(), p, 1);
  internal::CheckFinite("c", c);
  internal::CheckFinite("b", b);
  internal::CheckFinite("d", d);
  internal::CheckTolerance("tol", tol);
  b_ = b;
  d_ = d;
  const double feasibility_tol = tol * std::max({1.0, MaxAbs(b), MaxAbs(d)});
  const double optimality_tol = tol * std::max(1.0, MaxAbs(c));

  // Warm start when the previous basis is dual feasible for this c.
  warm_started_ = false;
  if (!basis_.empty()) {
    lambda_.noalias() = B_inv_.transpose() * c;
    warm_started_ = true;
    for (int k = 0; k < n && warm_started_; ++k) {
      if (KindOf(basis_[k]) == Kind::kEquality) continue;
      if (lambda_[k] < -optimality_tol) warm_started_ = false;
      lambda_[k] = std::max(lambda_[k], 0.0);
    }
  }
  std::fill(dependent_.begin(), dependent_.end(), 0);
  if (!warm_started_) {
    if (!HasColdBasis(c)) return SolveWithoutBasis(c, tol);
    ColdBasis(c);
  }
  for (int k = 0; k < n; ++k) rhs_B_[k] = Rhs(basis_[k], sign_[k]);

  LinearProgramResult result;
  const int max_iterations = 50 * (m + p + n) + 100;
  int degenerate_in_a_row = 0;
  for (iterations_ = 0; iterations_ < max_iterations; ++iterations_) {
    if (pivots_since_refactor_ >= kRefactorPeriod) {
      if (!Refactor()) {  // rounding made A_B singular: start over from the bounds
        if (!HasColdBasis(c)) return SolveWithoutBasis(c, tol);
        ColdBasis(c);
        for (int k = 0; k < n; ++k) rhs_B_[k] = Rhs(basis_[k], sign_[k]);
      }
    }
    x_.noalias() = B_inv_ * rhs_B_;
    const bool bland = degenerate_in_a_row >= kStallLimit;

    // The entering row. Equalities first, violated or not, so that every
    // vertex from then on satisfies C x = d exactly, not only within tol.
    // Then the most violated row (Bland: the first violated, in index order).
    int entering = -1;
    double entering_sign = 1.0;
    double worst = feasibility_tol;
    // Basic equalities hold at x by construction; the others are checked.
    bool equality_outside_basis = false;
    for (int e = 0; e < p; ++e) equality_outside_basis = equality_outside_basis || !in_basis_[m + e];
    if (equality_outside_basis) equality_residual_.noalias() = C_ * x_;
    for (int e = 0; e < p && entering < 0; ++e) {
      if (in_basis_[m + e] || dependent_[e]) continue;
      const double excess = equality_residual_[e] - d_[e];
      entering = m + e;
      entering_sign = excess >= 0.0 ? 1.0 : -1.0;
      worst = std::abs(excess) * inv_norm_C_[e];
    }
    auto consider = [&](int constraint, double violation, double sign) {
      if (violation > worst && !in_basis_[constraint] && !(bland && entering >= 0)) {
        entering = constraint;
        entering_sign = sign;
        worst = violation;
      }
    };
    if (entering < 0) {
      for (int i = 0; i < m; ++i) {
        double a_x = 0.0;
        for (int e = row_start_[i]; e < row_start_[i + 1]; ++e) a_x += value_[e] * x_[column_[e]];
        consider(i, (a_x - b_[i]) * inv_norm_A_[i], 1.0);
      }
      for (int e = 0; e < p && equality_outside_basis; ++e) {
        const double excess = (equality_residual_[e] - d_[e]) * inv_norm_C_[e];
        consider(m + e, std::abs(excess), excess > 0.0 ? 1.0 : -1.0);
      }
      for (int j = 0; j < n; ++j) consider(m + p + j, x_[j] - upper_[j], 1.0);
      for (int j = 0; j < n; ++j) consider(m + p + n + j, lower_[j] - x_[j], 1.0);
    }
    if (entering < 0) {
      result.status = LpStatus::kOptimal;
      result.x = x_;
      result.value = c.dot(x_);
      return result;
    }

    // α = A_B⁻ᵀ a_r: how the entering row is made of the basic ones.
    switch (KindOf(entering)) {
      case Kind::kInequality:
        alpha_.setZero();
        for (int e = row_start_[entering]; e < row_start_[entering + 1]; ++e) {
          alpha_ += value_[e] * B_inv_.row(column_[e]).transpose();
        }
        break;
      case Kind::kEquality:
        alpha_.noalias() = entering_sign * (B_inv_.transpose() * C_.row(entering - m).transpose());
        break;
      case Kind::kUpper: alpha_ = B_inv_.row(entering - m - p).transpose(); break;
      case Kind::kLower: alpha_ = -B_inv_.row(entering - m - p - n).transpose(); break;
    }

    // Harris' ratio test over the sign-constrained basic rows; equalities,
    // once basic, stay (their multipliers are free).
    const double pivot_floor = kRelativePivotTolerance * std::max(1.0, alpha_.cwiseAbs().maxCoeff());
    // ratio_[k] = λ_k / α_k for the candidates, +∞ for the others.
    auto ratio_bound = [&] {
      double bound = std::numeric_limits<double>::infinity();
      for (int k = 0; k < n; ++k) {
        ratio_[k] = std::numeric_limits<double>::infinity();
        if (alpha_[k] > pivot_floor && KindOf(basis_[k]) != Kind::kEquality) {
          const double inverse = 1.0 / alpha_[k];
          ratio_[k] = lambda_[k] * inverse;
          bound = std::min(bound, ratio_[k] + (bland ? 0.0 : optimality_tol * inverse));
        }
      }
      return bound;
    };
    double bound = ratio_bound();
    if (bound == std::numeric_limits<double>::infinity() && KindOf(entering) == Kind::kEquality &&
        worst <= feasibility_tol) {
      // A satisfied equality may enter from either side; when neither works
      // it depends on the basic equalities and stays out.
      entering_sign = -entering_sign;
      alpha_ = -alpha_;
      bound = ratio_bound();
      if (bound == std::numeric_limits<double>::infinity()) {
        dependent_[entering - m] = 1;
        continue;
      }
    }
    if (bound == std::numeric_limits<double>::infinity()) {
      // The violated row is a combination of the basic ones, nonnegative on
      // the inequalities: no x satisfies them all.
      result.status = LpStatus::kInfeasible;
      return result;
    }
    int leaving = -1;
    for (int k = 0; k < n; ++k) {
      if (ratio_[k] > bound * (1.0 + 1e-12) + 1e-300) continue;
      const bool better = leaving < 0 || (bland ? basis_[k] < basis_[leaving] : alpha_[k] > alpha_[leaving]);
      if (better) leaving = k;
    }
    const double theta = lambda_[leaving] / alpha_[leaving];
    degenerate_in_a_row = theta > 1e-6 * optimality_tol ? 0 : degenerate_in_a_row + 1;
    Pivot(leaving, entering, entering_sign, theta);
    for (int k = 0; k < n; ++k) {
      if (KindOf(basis_[k]) != Kind::kEquality) lambda_[k] = std::max(lambda_[k], 0.0);
    }
  }
  result.status = LpStatus::kIterationLimit;
  basis_.clear();
  return result;
}

}  // namespace actpoly
