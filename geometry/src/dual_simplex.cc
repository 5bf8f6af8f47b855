#include "actpoly/geometry/dual_simplex.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "actpoly/geometry/internal/clones.h"
#include "actpoly/geometry/internal/select.h"
#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"
#include "sparse_rows.h"

namespace actpoly {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Update swaps a changed basic row into A_B⁻ᵀ only when its pivot is at
// least this fraction of its α's largest entry (the update's growth is
// then at most 10); else it refactorises.
constexpr double kRowReplacementPivot = 0.1;

// 1/‖M_i‖ (0 for a zero row).
double InverseRowNorm(const Eigen::MatrixXd& M, Eigen::Index i) {
  const double norm = M.row(i).norm();
  return norm > 0.0 ? 1.0 / norm : 0.0;
}

Eigen::VectorXd InverseRowNorms(const Eigen::MatrixXd& M) {
  Eigen::VectorXd inverse(M.rows());
  for (Eigen::Index i = 0; i < M.rows(); ++i) inverse[i] = InverseRowNorm(M, i);
  return inverse;
}

// differs[i] ← the OR over j of the bits of now(i, j) XOR before(i, j):
// nonzero exactly when row i changed. Column by column (both are
// column-major, `now` with outer stride `stride`), integer operations only.
// Returns whether every entry of `now` is finite (as AllFinite: its
// exponent bits all set carry into the top bit when 1 is added to them).
ACTPOLY_CLONES bool RowDifferences(const double* now, Eigen::Index stride, const double* before, Eigen::Index n_rows,
                                   Eigen::Index n_cols, std::uint64_t* differs) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000, kExponentOne = 0x0010000000000000;
  std::uint64_t carries = 0;
  for (Eigen::Index i = 0; i < n_rows; ++i) differs[i] = 0;
  for (Eigen::Index j = 0; j < n_cols; ++j) {
    for (Eigen::Index i = 0; i < n_rows; ++i) {
      const std::uint64_t bits = std::bit_cast<std::uint64_t>(now[i + j * stride]);
      differs[i] |= bits ^ std::bit_cast<std::uint64_t>(before[i + j * n_rows]);
      carries |= (bits & kExponent) + kExponentOne;
    }
  }
  return (carries >> 63) == 0;
}

double MaxAbs(const Eigen::Ref<const Eigen::VectorXd>& v) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) largest = std::max(largest, std::abs(v[i]));
  }
  return largest;
}

// The column operations of the updates below, on n × n column-major
// matrices, one call each so that their short loops run inside the clone.

// M ← M − u vᵀ, skipping the columns whose v_j is zero.
ACTPOLY_CLONES void SubtractOuterProduct(double* M, const double* u, const double* v, Eigen::Index n) {
  for (Eigen::Index j = 0; j < n; ++j) {
    if (v[j] == 0.0) continue;
    double* column = M + j * n;
    for (Eigen::Index k = 0; k < n; ++k) column[k] -= v[j] * u[k];
  }
}

// out ← scale · Σ_t coefficient_t · M.col(column_t), t < count.
ACTPOLY_CLONES void CombineColumns(const double* M, Eigen::Index n, const int* column, const double* coefficient,
                                   int count, double scale, double* out) {
  for (Eigen::Index k = 0; k < n; ++k) out[k] = 0.0;
  for (int t = 0; t < count; ++t) {
    const double factor = scale * coefficient[t];
    const double* source = M + column[t] * n;
    for (Eigen::Index k = 0; k < n; ++k) out[k] += factor * source[k];
  }
}

// One Gauss–Jordan step: every column j ≠ k of W (from row k on; the rows
// above are zero in column k) and of `inverse` loses W(k, j) times column k.
ACTPOLY_CLONES void EliminateRow(double* W, double* inverse, Eigen::Index n, Eigen::Index k) {
  const double* w_k = W + k * n;
  const double* inverse_k = inverse + k * n;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double factor = W[j * n + k];
    if (j == k || factor == 0.0) continue;
    for (Eigen::Index i = k; i < n; ++i) W[j * n + i] -= factor * w_k[i];
    for (Eigen::Index i = 0; i < n; ++i) inverse[j * n + i] -= factor * inverse_k[i];
  }
}

// W⁻¹ by Gauss–Jordan elimination on columns, which are contiguous: at step
// k the column with the largest |W(k, j)|, j ≥ k, is swapped into place and
// scaled so that W(k, k) = 1, and its multiples clear row k in the other
// columns; the same column operations take I to W⁻¹. W is overwritten.
// False when W is singular (a zero pivot) or the inverse is not finite.
bool InvertByColumns(Eigen::MatrixXd& W, Eigen::MatrixXd& inverse) {
  const Eigen::Index n = W.rows();
  inverse.setIdentity(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index best = k;
    for (Eigen::Index j = k + 1; j < n; ++j) {
      if (std::abs(W(k, j)) > std::abs(W(k, best))) best = j;
    }
    if (!(std::abs(W(k, best)) > 0.0)) return false;
    if (best != k) {
      W.col(k).swap(W.col(best));
      inverse.col(k).swap(inverse.col(best));
    }
    const double scale = 1.0 / W(k, k);
    W.col(k).tail(n - k) *= scale;
    inverse.col(k) *= scale;
    EliminateRow(W.data(), inverse.data(), n, k);
  }
  return inverse.allFinite();
}

}  // namespace

DualSimplex::DualSimplex(Eigen::MatrixXd A, Eigen::MatrixXd C, Eigen::VectorXd lower, Eigen::VectorXd upper)
    : A_(std::move(A)),
      C_(std::move(C)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      inv_norm_A_(InverseRowNorms(A_)),
      inv_norm_C_(InverseRowNorms(C_)),
      sparse_A_(std::make_shared<internal::SparseRows>(A_)),
      sparse_C_(std::make_shared<internal::SparseRows>(C_)) {
  const Eigen::Index n = A_.cols();
  internal::CheckSize("C", C_.rows(), C_.cols(), -1, n);
  internal::CheckSize("lower", lower_.rows(), lower_.cols(), n, 1);
  internal::CheckSize("upper", upper_.rows(), upper_.cols(), n, 1);
  internal::CheckFinite("A", A_);
  internal::CheckFinite("C", C_);
  internal::CheckOrdered("lower", lower_, "upper", upper_);
  const Eigen::Index constraints = A_.rows() + C_.rows() + 2 * n;
  violation_offset_.assign(static_cast<std::size_t>(constraints), 0.0);
  violation_.resize(constraints);
  dependent_.assign(static_cast<std::size_t>(C_.rows()), 0);
  b_.resize(A_.rows());
  d_.resize(C_.rows());
  rhs_B_.resize(n);
  B_inv_T_.resize(n, n);
  lambda_.resize(n);
  x_.resize(n);
  equality_residual_.resize(C_.rows());
  alpha_.resize(n);
  ratio_.resize(n);
  relaxed_ratio_.resize(n);
  row_.resize(n);
  A_B_T_.resize(n, n);
}

void DualSimplex::Update(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& C,
                         const Eigen::Ref<const Eigen::VectorXd>& lower,
                         const Eigen::Ref<const Eigen::VectorXd>& upper) {
  internal::CheckSize("A", A.rows(), A.cols(), A_.rows(), A_.cols());
  internal::CheckSize("C", C.rows(), C.cols(), C_.rows(), C_.cols());
  internal::CheckSize("lower", lower.rows(), lower.cols(), lower_.size(), 1);
  internal::CheckSize("upper", upper.rows(), upper.cols(), upper_.size(), 1);
  internal::CheckOrdered("lower", lower, "upper", upper);
  // Which rows changed, and whether A and C are finite, in one pass each.
  row_differs_A_.resize(static_cast<std::size_t>(A.rows()));
  row_differs_C_.resize(static_cast<std::size_t>(C.rows()));
  if (!RowDifferences(A.data(), A.outerStride(), A_.data(), A.rows(), A.cols(), row_differs_A_.data())) {
    internal::ThrowNotFinite("A", A);
  }
  if (!RowDifferences(C.data(), C.outerStride(), C_.data(), C.rows(), C.cols(), row_differs_C_.data())) {
    internal::ThrowNotFinite("C", C);
  }
  lower_ = lower;
  upper_ = upper;
  const int m = static_cast<int>(A_.rows());
  changed_.clear();
  ReplaceRows(A, 0, row_differs_A_, A_, inv_norm_A_, sparse_A_);
  ReplaceRows(C, m, row_differs_C_, C_, inv_norm_C_, sparse_C_);
  // Each basic row that changed is swapped into A_B⁻ᵀ as a pivot swaps one
  // in — cheap for the few rows a motion's next sample moves — unless that
  // would reach the refactorisation period or take a small pivot.
  bool refactor = false;
  for (std::size_t t = 0; t < changed_.size() && !refactor; ++t) {
    const auto k = static_cast<Eigen::Index>(changed_[t]);
    EnteringColumn(basis_[changed_[t]], sign_[changed_[t]]);
    refactor = pivots_since_refactor_ + 1 >= kRefactorPeriod ||
               !(std::abs(alpha_[k]) >= kRowReplacementPivot * alpha_.cwiseAbs().maxCoeff());
    if (!refactor) ReplaceBasicRow(k);
  }
  if (refactor && !Refactor()) basis_.clear();
}

// M replaces `stored`, whose rows are the constraints from `offset` on and
// differ where `differs` is nonzero (RowDifferences): the positions in the
// basis of the rows that change are appended to changed_, and those rows
// are copied, their inverse norms and sparse values redone (the sparse rows
// rebuilt when a row's zeros moved; copied first when another solver shares
// them).
void DualSimplex::ReplaceRows(const Eigen::Ref<const Eigen::MatrixXd>& M, int offset,
                              const std::vector<std::uint64_t>& differs, Eigen::MatrixXd& stored,
                              Eigen::VectorXd& inv_norm, std::shared_ptr<internal::SparseRows>& sparse) {
  for (std::size_t k = 0; k < basis_.size(); ++k) {
    const Eigen::Index r = basis_[k] - offset;
    if (r >= 0 && r < M.rows() && differs[static_cast<std::size_t>(r)] != 0) changed_.push_back(static_cast<int>(k));
  }
  bool rebuild = false;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (differs[static_cast<std::size_t>(i)] == 0) continue;
    double squares = 0.0;  // summed as InverseRowNorm's norm() sums them
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      const double value = M.data()[i + j * M.outerStride()];
      stored(i, j) = value;
      squares += value * value;
    }
    inv_norm[i] = squares > 0.0 ? 1.0 / std::sqrt(squares) : 0.0;
    if (rebuild) continue;
    if (sparse.use_count() > 1) sparse = std::make_shared<internal::SparseRows>(*sparse);
    rebuild = !sparse->RefillRow(static_cast<int>(i), stored);
  }
  if (rebuild) sparse = std::make_shared<internal::SparseRows>(stored);
}

// x = A_B⁻¹ b_B: x_j is column j of A_B⁻ᵀ dotted with b_B.
void DualSimplex::ComputeVertex() {
  for (Eigen::Index j = 0; j < x_.size(); ++j) x_[j] = B_inv_T_.col(j).dot(rhs_B_);
}

// The right-hand side of a constraint in its orientation `sign`.
double DualSimplex::Rhs(int constraint, double sign) const {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  switch (KindOf(constraint)) {
    case Kind::kInequality:
      return b_[constraint];
    case Kind::kEquality:
      return sign * d_[constraint - m];
    case Kind::kUpper:
      return upper_[constraint - m - p];
    case Kind::kLower:
      return -lower_[constraint - m - p - n];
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
  lambda_floor_.assign(static_cast<std::size_t>(n), 0.0);
  std::fill(violation_offset_.begin(), violation_offset_.end(), 0.0);
  B_inv_T_.setZero();
  for (int j = 0; j < n; ++j) {
    const bool use_upper = c[j] > 0.0 || (c[j] == 0.0 && std::isfinite(upper_[j]));
    basis_[j] = use_upper ? m + p + j : m + p + n + j;
    violation_offset_[basis_[j]] = -kInfinity;
    B_inv_T_(j, j) = use_upper ? 1.0 : -1.0;
    lambda_[j] = std::abs(c[j]);
  }
  pivots_since_refactor_ = 0;
}

// A_B⁻ᵀ from scratch (the inverse of A_Bᵀ, whose columns are the basic
// rows); false when A_B has become singular.
bool DualSimplex::Refactor() {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  A_B_T_.setZero();
  for (int k = 0; k < n; ++k) {
    const int r = basis_[k];
    switch (KindOf(r)) {
      case Kind::kInequality:
        A_B_T_.col(k) = A_.row(r).transpose();
        break;
      case Kind::kEquality:
        A_B_T_.col(k) = sign_[k] * C_.row(r - m).transpose();
        break;
      case Kind::kUpper:
        A_B_T_(r - m - p, k) = 1.0;
        break;
      case Kind::kLower:
        A_B_T_(r - m - p - n, k) = -1.0;
        break;
    }
  }
  if (!InvertByColumns(A_B_T_, B_inv_T_)) return false;
  pivots_since_refactor_ = 0;
  return true;
}

// A_B⁻ᵀ after the row whose α = A_B⁻ᵀa is in alpha_ replaces basic row k
// (Sherman–Morrison): column k of A_B⁻¹ (row k of A_B⁻ᵀ) divided by the
// pivot α_k, and that row's multiple α_j subtracted from each other row j.
// row_ keeps the new row k.
void DualSimplex::ReplaceBasicRow(Eigen::Index k) {
  row_ = B_inv_T_.row(k).transpose() / alpha_[k];
  SubtractOuterProduct(B_inv_T_.data(), alpha_.data(), row_.data(), row_.size());
  B_inv_T_.row(k) = row_.transpose();
  ++pivots_since_refactor_;
}

// Row `entering` (oriented by `sign`, multiplier θ) replaces basic row
// `leaving`: λ ← λ − θα, λ_leaving ← θ; A_B⁻ᵀ by ReplaceBasicRow; and
// x ← x + (b_r − a_rᵀx)·(new column `leaving`), which keeps the other basic
// rows tight and makes row r so (a_x = a_rᵀx, oriented like b_r).
void DualSimplex::Pivot(int leaving, int entering, double sign, double theta, double a_x) {
  lambda_ -= theta * alpha_;
  lambda_[leaving] = theta;
  ReplaceBasicRow(leaving);
  rhs_B_[leaving] = Rhs(entering, sign);
  x_ += (rhs_B_[leaving] - a_x) * row_;
  violation_offset_[basis_[leaving]] = 0.0;
  violation_offset_[entering] = -kInfinity;
  basis_[leaving] = entering;
  sign_[leaving] = sign;
  lambda_floor_[leaving] = KindOf(entering) == Kind::kEquality ? -kInfinity : 0.0;
}

// c = A_Bᵀλ: a basic equality row r, oriented by sign, adds sign·λ to y_r.
bool DualSimplex::EqualityMultipliers(Eigen::VectorXd& y) const {
  if (basis_.empty()) return false;
  const int m = static_cast<int>(A_.rows());
  y.setZero(C_.rows());
  for (size_t k = 0; k < basis_.size(); ++k) {
    if (KindOf(basis_[k]) == Kind::kEquality) y[basis_[k] - m] += sign_[k] * lambda_[static_cast<Eigen::Index>(k)];
  }
  return true;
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

// Warm start when the previous basis is dual feasible for this c, else the
// bounds' basis; false when there is none (SolveWithoutBasis then).
bool DualSimplex::StartBasis(const Eigen::Ref<const Eigen::VectorXd>& c, double optimality_tol) {
  const int n = static_cast<int>(A_.cols());
  warm_started_ = false;
  if (!basis_.empty()) {
    lambda_.setZero();
    for (int j = 0; j < n; ++j) {
      if (c[j] != 0.0) lambda_ += c[j] * B_inv_T_.col(j);
    }
    warm_started_ = true;
    for (int k = 0; k < n && warm_started_; ++k) {
      if (lambda_floor_[k] < 0.0) continue;
      if (lambda_[k] < -optimality_tol) warm_started_ = false;
      lambda_[k] = std::max(lambda_[k], 0.0);
    }
  }
  std::fill(dependent_.begin(), dependent_.end(), 0);
  if (!warm_started_) {
    if (!HasColdBasis(c)) return false;
    ColdBasis(c);
  }
  for (int k = 0; k < n; ++k) rhs_B_[k] = Rhs(basis_[k], sign_[k]);
  ComputeVertex();
  return true;
}

// Pricing: the entering row, −1 when x is feasible. Equalities first,
// violated or not, so that every vertex from then on satisfies C x = d
// exactly, not only within tol. Then the most violated row (Bland: the
// first violated, in index order). Sets its orientation and its violation
// (in units of its norm).
int DualSimplex::EnteringRow(bool bland, double feasibility_tol, double& sign, double& violation_out) {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  sign = 1.0;
  violation_out = feasibility_tol;
  sparse_C_->Product(x_, equality_residual_.data());
  equality_residual_ -= d_;
  for (int e = 0; e < p; ++e) {
    if (IsBasic(m + e) || dependent_[e]) continue;
    sign = equality_residual_[e] >= 0.0 ? 1.0 : -1.0;
    violation_out = std::abs(equality_residual_[e]) * inv_norm_C_[e];
    return m + e;
  }
  // Every constraint's violation (−∞ for the basic ones), and the largest —
  // computed without branches, since which row wins is unpredictable.
  const double worst = feasibility_tol;
  double* violation = violation_.data();
  const double* offset = violation_offset_.data();
  for (int i = 0; i < m; ++i) violation[i] = (sparse_A_->Dot(i, x_) - b_[i]) * inv_norm_A_[i] + offset[i];
  for (int e = 0; e < p; ++e) violation[m + e] = std::abs(equality_residual_[e]) * inv_norm_C_[e] + offset[m + e];
  for (int j = 0; j < n; ++j) violation[m + p + j] = x_[j] - upper_[j] + offset[m + p + j];
  for (int j = 0; j < n; ++j) violation[m + p + n + j] = lower_[j] - x_[j] + offset[m + p + n + j];
  const int constraints = m + p + 2 * n;
  double largest = worst;
  if (bland) {
    for (int i = 0; i < constraints && largest == worst; ++i) largest = violation[i] > worst ? violation[i] : worst;
  } else {
    for (int i = 0; i < constraints; ++i) largest = std::max(largest, violation[i]);
  }
  int entering = -1;
  for (int i = 0; i < constraints && largest > worst && entering < 0; ++i) {
    if (violation[i] == largest) entering = i;
  }
  if (entering >= 0 && KindOf(entering) == Kind::kEquality) sign = equality_residual_[entering - m] > 0.0 ? 1.0 : -1.0;
  violation_out = largest;
  return entering;
}

// α = A_B⁻ᵀ a_r: how the entering row (oriented by sign) is made of the
// basic ones.
void DualSimplex::EnteringColumn(int entering, double sign) {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  switch (KindOf(entering)) {
    case Kind::kInequality:
    case Kind::kEquality: {
      const internal::SparseRows& rows = entering < m ? *sparse_A_ : *sparse_C_;
      const std::size_t first = rows.First(entering < m ? entering : entering - m);
      CombineColumns(B_inv_T_.data(), n, &rows.column[first], &rows.value[first], rows.width, sign, alpha_.data());
      break;
    }
    case Kind::kUpper:
      alpha_ = B_inv_T_.col(entering - m - p);
      break;
    case Kind::kLower:
      alpha_ = -B_inv_T_.col(entering - m - p - n);
      break;
  }
}

// Harris' ratio test, first pass, over the sign-constrained basic rows
// (equalities, once basic, stay: their multipliers are free): ratio_[k] =
// λ_k / α_k for the candidates, +∞ for the others, by selects the compiler
// vectorises; returns the least relaxed ratio (λ_k + slack) / α_k.
double DualSimplex::RatioBound(double harris_slack) {
  const int n = static_cast<int>(A_.cols());
  const double pivot_floor = kRelativePivotTolerance * std::max(1.0, alpha_.cwiseAbs().maxCoeff());
  for (int k = 0; k < n; ++k) {
    const bool candidate = (alpha_[k] > pivot_floor) & (lambda_floor_[k] == 0.0);
    const double inverse = 1.0 / alpha_[k];
    ratio_[k] = internal::Select(candidate, lambda_[k] * inverse, kInfinity);
    relaxed_ratio_[k] = internal::Select(candidate, (lambda_[k] + harris_slack) * inverse, kInfinity);
  }
  double bound = kInfinity;
  for (int k = 0; k < n; ++k) bound = std::min(bound, relaxed_ratio_[k]);
  return bound;
}

// Harris' second pass: among the rows whose ratio is within the bound, the
// largest pivot (Bland: the smallest constraint index).
int DualSimplex::LeavingRow(double bound, bool bland) const {
  const int n = static_cast<int>(A_.cols());
  int leaving = -1, leaving_row = std::numeric_limits<int>::max();
  double leaving_alpha = -kInfinity;
  const double ratio_limit = bound * (1.0 + 1e-12) + 1e-300;
  for (int k = 0; k < n; ++k) {
    const bool better = (ratio_[k] <= ratio_limit) & (bland ? basis_[k] < leaving_row : alpha_[k] > leaving_alpha);
    leaving = better ? k : leaving;
    leaving_row = better ? basis_[k] : leaving_row;
    leaving_alpha = internal::Select(better, alpha_[k], leaving_alpha);
  }
  return leaving;
}

// a_rᵀx in the entering row's orientation.
double DualSimplex::EnteringActivity(int entering, double sign) const {
  const int m = static_cast<int>(A_.rows());
  const int p = static_cast<int>(C_.rows());
  const int n = static_cast<int>(A_.cols());
  switch (KindOf(entering)) {
    case Kind::kInequality:
      return sparse_A_->Dot(entering, x_);
    case Kind::kEquality:
      return sign * sparse_C_->Dot(entering - m, x_);
    case Kind::kUpper:
      return x_[entering - m - p];
    case Kind::kLower:
      return -x_[entering - m - p - n];
  }
  return 0.0;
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
  if (!StartBasis(c, optimality_tol)) return SolveWithoutBasis(c, tol);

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
      ComputeVertex();
    }
    const bool bland = degenerate_in_a_row >= kStallLimit;
    double sign = 1.0, violation = 0.0;
    const int entering = EnteringRow(bland, feasibility_tol, sign, violation);
    if (entering < 0) {
      result.status = LpStatus::kOptimal;
      result.x = x_;
      result.value = c.dot(x_);
      return result;
    }
    EnteringColumn(entering, sign);
    const double harris_slack = bland ? 0.0 : optimality_tol;
    double bound = RatioBound(harris_slack);
    if (bound == kInfinity && KindOf(entering) == Kind::kEquality && violation <= feasibility_tol) {
      // A satisfied equality may enter from either side; when neither works
      // it depends on the basic equalities and stays out.
      sign = -sign;
      alpha_ = -alpha_;
      bound = RatioBound(harris_slack);
      if (bound == kInfinity) {
        dependent_[entering - m] = 1;
        continue;
      }
    }
    if (bound == kInfinity) {
      // The violated row is a combination of the basic ones, nonnegative on
      // the inequalities: no x satisfies them all.
      result.status = LpStatus::kInfeasible;
      return result;
    }
    const int leaving = LeavingRow(bound, bland);
    const double theta = lambda_[leaving] / alpha_[leaving];
    degenerate_in_a_row = theta > 1e-6 * optimality_tol ? 0 : degenerate_in_a_row + 1;
    Pivot(leaving, entering, sign, theta, EnteringActivity(entering, sign));
    for (int k = 0; k < n; ++k) lambda_[k] = std::max(lambda_[k], lambda_floor_[k]);
  }
  result.status = LpStatus::kIterationLimit;
  basis_.clear();
  return result;
}

}  // namespace actpoly
