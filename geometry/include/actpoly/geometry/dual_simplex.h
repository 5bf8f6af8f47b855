#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "actpoly/geometry/linear_program.h"

namespace actpoly {

namespace internal {
struct SparseRows;
}  // namespace internal

/**
 * A bounded dual simplex for sequences of small LPs that share their matrices:
 *
 *   max cᵀx  subject to  A x ≤ b,  C x = d,  lower ≤ x ≤ upper,
 *
 * A, C and the bounds fixed at construction; c, b and d given per solve. It
 * is the solver of the per-query hot paths (the lifted containment LP, the
 * support queries of the feasible-region projection); SolveLinearProgram
 * stays the general one (free variables, unboundedness).
 *
 * It works on the inequality form. A basis is n active constraints B (rows
 * of A, rows of C, bounds), with vertex x = A_B⁻¹ b_B and multipliers
 * λ = A_B⁻ᵀ c kept dual feasible: λ ≥ 0, free for rows of C. Each pivot
 * enters a row violated at x and drops the basic row the ratio test picks,
 * until x is feasible and so optimal. The bounds give the first basis: for
 * each variable the bound its objective coefficient pushes against. Dual
 * feasibility does not depend on b and d, so the last basis is a warm start
 * for the next solve whenever its multipliers stay ≥ 0 under the new c —
 * always when c is unchanged, as for a stream of nearby queries.
 *
 * Pivot rules: rows of C enter first, so vertices satisfy C x = d exactly;
 * then the most violated row (distance, in units of its norm) enters;
 * the leaving row comes from Harris' two-pass ratio test, preferring large
 * pivots. After kStallLimit consecutive degenerate pivots both choices switch
 * to Bland's rule (smallest index) until the dual objective moves again, so
 * the method cannot cycle. A_B⁻ᵀ is updated by a rank-one formula and
 * refactorised every kRefactorPeriod pivots; x follows each pivot along the
 * new column of A_B⁻¹ (x ← x + (b_r − a_rᵀx) A_B⁻¹e_leaving) and is
 * recomputed from A_B⁻¹ b_B at the start of a solve and at each
 * refactorisation.
 */
class DualSimplex {
 public:
  /** @throws std::invalid_argument for mismatched sizes, a non-finite entry
   * of A or C, a NaN bound or lower > upper (each named). */
  DualSimplex(Eigen::MatrixXd A, Eigen::MatrixXd C, Eigen::VectorXd lower, Eigen::VectorXd upper);

  /** Replaces A, C and the bounds by ones of the same sizes — the next LP of
   * a sequence whose matrices drift (a motion's samples) — keeping the last
   * basis as the next solve's start when it is still nonsingular (Maximise
   * then checks that it is still dual feasible, else starts from the
   * bounds). Only the rows that changed are redone: each basic one is
   * swapped into A_B⁻¹ by the rank-one update of a pivot (counted towards
   * kRefactorPeriod), or A_B is refactorised when that pivot would be small.
   * @throws std::invalid_argument as the constructor, and for other sizes. */
  void Update(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& C,
              const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper);

  /**
   * Solves the LP for this c, b, d, starting from the last basis when it is
   * still dual feasible, else from the bounds. When some variable lacks the
   * finite bound its objective pushes against (an upper bound when c_j > 0,
   * a lower one when c_j < 0, either when c_j = 0) there is no first basis:
   * that solve goes to SolveLinearProgram, which can also report kUnbounded.
   * @param tol feasibility tolerance relative to max(1, ‖b‖∞, ‖d‖∞) and
   *   optimality tolerance relative to max(1, ‖c‖∞).
   * @throws std::invalid_argument for wrong sizes or a non-finite entry.
   */
  [[nodiscard]] LinearProgramResult Maximise(const Eigen::Ref<const Eigen::VectorXd>& c,
                                             const Eigen::Ref<const Eigen::VectorXd>& b,
                                             const Eigen::Ref<const Eigen::VectorXd>& d, double tol);

  /** After a solve that returned kOptimal: the multipliers y of the rows of
   * C at the optimum (c = Aᵀμ + Cᵀy + the bounds' multipliers, μ ≥ 0), or
   * false when that solve was not by the dual simplex (SolveLinearProgram,
   * which keeps no multipliers). */
  bool EqualityMultipliers(Eigen::VectorXd& y) const;

  int num_variables() const { return static_cast<int>(A_.cols()); }
  int iterations() const { return iterations_; }       ///< pivots of the last solve
  bool warm_started() const { return warm_started_; }  ///< the last solve began at the previous basis

  static constexpr int kStallLimit = 20;
  static constexpr int kRefactorPeriod = 32;

 private:
  enum class Kind { kInequality, kEquality, kUpper, kLower };
  Kind KindOf(int constraint) const {
    const auto i = static_cast<Eigen::Index>(constraint);
    if (i < A_.rows()) return Kind::kInequality;
    if (i < A_.rows() + C_.rows()) return Kind::kEquality;
    return i < A_.rows() + C_.rows() + A_.cols() ? Kind::kUpper : Kind::kLower;
  }
  double Rhs(int constraint, double sign) const;
  bool IsBasic(int constraint) const { return violation_offset_[static_cast<std::size_t>(constraint)] < 0.0; }
  bool HasColdBasis(const Eigen::Ref<const Eigen::VectorXd>& c) const;
  void ColdBasis(const Eigen::Ref<const Eigen::VectorXd>& c);
  LinearProgramResult SolveWithoutBasis(const Eigen::Ref<const Eigen::VectorXd>& c, double tol);
  // The steps of Maximise.
  bool StartBasis(const Eigen::Ref<const Eigen::VectorXd>& c, double optimality_tol);
  int EnteringRow(bool bland, double feasibility_tol, double& sign, double& violation);
  void EnteringColumn(int entering, double sign);
  double RatioBound(double harris_slack);
  int LeavingRow(double bound, bool bland) const;
  double EnteringActivity(int entering, double sign) const;
  bool Refactor();
  void ReplaceRows(const Eigen::Ref<const Eigen::MatrixXd>& M, int offset, const std::vector<std::uint64_t>& differs,
                   Eigen::MatrixXd& stored, Eigen::VectorXd& inv_norm, std::shared_ptr<internal::SparseRows>& sparse);
  void ReplaceBasicRow(Eigen::Index k);
  void Pivot(int leaving, int entering, double sign, double theta, double a_x);
  void ComputeVertex();

  Eigen::MatrixXd A_, C_;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd inv_norm_A_, inv_norm_C_;
  // Shared by copies of the solver until an Update of one changes them.
  std::shared_ptr<internal::SparseRows> sparse_A_, sparse_C_;

  // The basis: constraint indices (inequalities 0…m−1, equalities m…m+p−1,
  // upper bounds m+p…m+p+n−1, lower bounds after them), the orientation of
  // each basic row (−1 for an equality entered from below), its right-hand
  // side, A_B⁻ᵀ (stored transposed, so that column j — row j of A_B⁻¹ — is
  // contiguous: α and λ are sums of these columns), the multipliers and the
  // vertex.
  std::vector<int> basis_;
  std::vector<double> sign_;
  std::vector<double> lambda_floor_;      // per basic row: 0, or −∞ for an equality (its multiplier is free)
  std::vector<double> violation_offset_;  // per constraint: −∞ when basic, else 0 (added to its violation)
  std::vector<char> dependent_;           // rows of C that depend on the basic ones (this solve)
  std::vector<int> changed_;              // positions in the basis whose rows the last Update changed
  Eigen::VectorXd b_, d_;
  Eigen::VectorXd rhs_B_;
  Eigen::MatrixXd B_inv_T_;
  Eigen::VectorXd lambda_, x_;
  int pivots_since_refactor_ = 0;

  // Scratch, sized once.
  std::vector<std::uint64_t> row_differs_A_, row_differs_C_;  // per row of A, C in Update: nonzero where it changed
  Eigen::VectorXd equality_residual_, violation_, alpha_, ratio_, relaxed_ratio_, row_;
  Eigen::MatrixXd A_B_T_;

  int iterations_ = 0;
  bool warm_started_ = false;
};

}  // namespace actpoly
