#include "actpoly/geometry/linear_program.h"

#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <vector>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

// Entries of magnitude below this are not used as pivots; the constraint
// rows are unit-normalised, so tableau entries are of order one.

// A dense simplex tableau [T | rhs] with one basic column per row.
class Tableau {
 public:
  Tableau(Eigen::Index rows, Eigen::Index columns, double feasibility_tol)
      : T_(Eigen::MatrixXd::Zero(rows, columns + 1)), basis_(rows, -1), feasibility_tol_(feasibility_tol) {}

  Eigen::MatrixXd& T() { return T_; }
  std::vector<Eigen::Index>& basis() { return basis_; }
  Eigen::Index columns() const { return T_.cols() - 1; }
  double rhs(Eigen::Index i) const { return T_(i, T_.cols() - 1); }

  void Pivot(Eigen::Index row, Eigen::Index column) {
    T_.row(row) /= T_(row, column);
    for (Eigen::Index i = 0; i < T_.rows(); ++i) {
      if (i != row && T_(i, column) != 0.0) T_.row(i) -= T_(i, column) * T_.row(row);
    }
    basis_[row] = column;
  }

  // Maximises objectiveᵀy over the columns with allowed[j]; the entering
  // column by Bland's rule (the first improving one).
  LpStatus Maximise(const Eigen::VectorXd& objective, const std::vector<bool>& allowed, double tol) {
    const Eigen::Index rows = T_.rows();
    const Eigen::Index max_iterations = 50 * (rows + columns()) + 100;
    for (Eigen::Index iteration = 0; iteration < max_iterations; ++iteration) {
      Eigen::Index entering = -1;
      for (Eigen::Index j = 0; j < columns() && entering < 0; ++j) {
        if (!allowed[j]) continue;
        double reduced = objective(j);
        for (Eigen::Index i = 0; i < rows; ++i) reduced -= objective(basis_[i]) * T_(i, j);
        if (reduced > tol) entering = j;
      }
      if (entering < 0) return LpStatus::kOptimal;
      // Harris' two-pass ratio test: the smallest ratio with the right-hand
      // sides relaxed by the feasibility tolerance, then, among the rows within
      // it, the largest pivot (small pivots are what ruins a dense tableau).
      double bound = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < rows; ++i) {
        if (T_(i, entering) > kRelativePivotTolerance)
          bound = std::min(bound, (std::max(rhs(i), 0.0) + feasibility_tol_) / T_(i, entering));
      }
      if (bound == std::numeric_limits<double>::infinity()) return LpStatus::kUnbounded;
      Eigen::Index leaving = -1;
      for (Eigen::Index i = 0; i < rows; ++i) {
        if (T_(i, entering) <= kRelativePivotTolerance || std::max(rhs(i), 0.0) / T_(i, entering) > bound) continue;
        if (leaving < 0 || T_(i, entering) > T_(leaving, entering)) leaving = i;
      }
      Pivot(leaving, entering);
    }
    return LpStatus::kIterationLimit;
  }

 private:
  Eigen::MatrixXd T_;
  std::vector<Eigen::Index> basis_;
  double feasibility_tol_;
};

// The tableau's x carries the rounding of every pivot, and the Harris ratio
// test lets right-hand sides go negative within the tolerance: over the
// hundreds of degenerate pivots of a large H-rep's vertex that adds up to
// a point well outside. The basis names the vertex: x is recomputed from the
// original rows it makes tight (the inequalities whose slack is not basic,
// and the equalities), by least squares.
void Polish(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
            const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& d,
            const std::vector<Eigen::Index>& basis, Eigen::Index first_slack, Eigen::VectorXd& x) {
  std::vector<bool> slack_basic(static_cast<std::size_t>(A.rows()), false);
  for (const Eigen::Index column : basis) {
    if (column >= first_slack && column < first_slack + A.rows()) {
      slack_basic[static_cast<std::size_t>(column - first_slack)] = true;
    }
  }
  std::vector<Eigen::Index> tight;
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    if (!slack_basic[static_cast<std::size_t>(i)]) tight.push_back(i);
  }
  const Eigen::Index n = x.size();
  Eigen::MatrixXd M(static_cast<Eigen::Index>(tight.size()) + C.rows(), n);
  Eigen::VectorXd r(M.rows());
  for (std::size_t t = 0; t < tight.size(); ++t) {
    M.row(static_cast<Eigen::Index>(t)) = A.row(tight[t]);
    r(static_cast<Eigen::Index>(t)) = b(tight[t]);
  }
  M.bottomRows(C.rows()) = C;
  r.tail(C.rows()) = d;
  if (M.rows() == 0) return;
  // The correction from x, so that directions the tight rows leave free
  // keep the tableau's value.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(M);
  x += cod.solve(r - M * x);
}

}  // namespace

LinearProgramResult SolveLinearProgram(const Eigen::Ref<const Eigen::VectorXd>& c,
                                       const Eigen::Ref<const Eigen::MatrixXd>& A,
                                       const Eigen::Ref<const Eigen::VectorXd>& b,
                                       const Eigen::Ref<const Eigen::MatrixXd>& C,
                                       const Eigen::Ref<const Eigen::VectorXd>& d, double tol) {
  const Eigen::Index n = c.rows();
  internal::CheckSize("A", A.rows(), A.cols(), -1, n);
  internal::CheckSize("b", b.rows(), b.cols(), A.rows(), 1);
  internal::CheckSize("C", C.rows(), C.cols(), -1, n);
  internal::CheckSize("d", d.rows(), d.cols(), C.rows(), 1);
  internal::CheckFinite("c", c);
  internal::CheckFinite("A", A);
  internal::CheckFinite("b", b);
  internal::CheckFinite("C", C);
  internal::CheckFinite("d", d);
  internal::CheckTolerance("tol", tol);

  double scale = 1.0;
  if (b.rows() > 0) scale = std::max(scale, b.cwiseAbs().maxCoeff());
  if (d.rows() > 0) scale = std::max(scale, d.cwiseAbs().maxCoeff());
  const double feasibility_tol = tol * scale;
  const double optimality_tol = tol * std::max(1.0, c.cwiseAbs().maxCoeff());

  // Standard form: x = x⁺ − x⁻ ≥ 0, a slack per inequality, an artificial
  // per equality and per inequality whose right-hand side is negative.
  const Eigen::Index m = A.rows();
  const Eigen::Index p = C.rows();
  Eigen::Index artificials = p;
  for (Eigen::Index i = 0; i < m; ++i) artificials += b(i) < 0.0 ? 1 : 0;
  const Eigen::Index first_slack = 2 * n;
  const Eigen::Index first_artificial = first_slack + m;
  const Eigen::Index columns = first_artificial + artificials;

  Tableau tableau(m + p, columns, feasibility_tol);
  Eigen::MatrixXd& T = tableau.T();
  Eigen::Index next_artificial = first_artificial;
  for (Eigen::Index i = 0; i < m + p; ++i) {
    const bool inequality = i < m;
    const double sign = (inequality ? b(i) : d(i - m)) < 0.0 ? -1.0 : 1.0;
    const auto row = inequality ? A.row(i) : C.row(i - m);
    T.row(i).segment(0, n) = sign * row;
    T.row(i).segment(n, n) = -sign * row;
    if (inequality) T(i, first_slack + i) = sign;
    T(i, columns) = sign * (inequality ? b(i) : d(i - m));
    if (inequality && sign > 0.0) {
      tableau.basis()[i] = first_slack + i;
    } else {
      T(i, next_artificial) = 1.0;
      tableau.basis()[i] = next_artificial++;
    }
  }

  LinearProgramResult result;
  std::vector<bool> allowed(columns, true);
  if (artificials > 0) {
    Eigen::VectorXd phase1 = Eigen::VectorXd::Zero(columns);
    phase1.tail(artificials).setConstant(-1.0);
    const LpStatus status = tableau.Maximise(phase1, allowed, feasibility_tol * 1e-3);
    if (status == LpStatus::kIterationLimit) {
      result.status = status;
      return result;
    }
    double infeasibility = 0.0;
    for (Eigen::Index i = 0; i < m + p; ++i) {
      if (tableau.basis()[i] >= first_artificial) infeasibility += tableau.rhs(i);
    }
    if (infeasibility > feasibility_tol) {
      result.status = LpStatus::kInfeasible;
      return result;
    }
    // Drive the remaining (zero) artificials out of the basis; a row with no
    // usable pivot is redundant and keeps its artificial at zero.
    for (Eigen::Index i = 0; i < m + p; ++i) {
      if (tableau.basis()[i] < first_artificial) continue;
      for (Eigen::Index j = 0; j < first_artificial; ++j) {
        if (std::abs(T(i, j)) > kRelativePivotTolerance) {
          tableau.Pivot(i, j);
          break;
        }
      }
    }
    std::fill(allowed.begin() + first_artificial, allowed.end(), false);
  }

  Eigen::VectorXd phase2 = Eigen::VectorXd::Zero(columns);
  phase2.head(n) = c;
  phase2.segment(n, n) = -c;
  result.status = tableau.Maximise(phase2, allowed, optimality_tol * 1e-3);
  if (result.status != LpStatus::kOptimal) return result;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(columns);
  for (Eigen::Index i = 0; i < m + p; ++i) y(tableau.basis()[i]) = tableau.rhs(i);
  result.x = y.head(n) - y.segment(n, n);
  Polish(A, b, C, d, tableau.basis(), first_slack, result.x);
  const bool feasible = (m == 0 || (A * result.x - b).maxCoeff() <= 10.0 * feasibility_tol) &&
                        (p == 0 || (C * result.x - d).cwiseAbs().maxCoeff() <= 10.0 * feasibility_tol);
  if (!feasible) {
    result.status = LpStatus::kIterationLimit;
    return result;
  }
  result.value = c.dot(result.x);
  return result;
}

}  // namespace actpoly
