#pragma once

#include <Eigen/Core>

#include "actpoly/geometry/convex_set.h"

namespace actpoly {

/**
 * A polyhedron in H-representation, P = { x ∈ Rᵈ : A x ≤ b, C x = d }.
 *
 * Invariants (docs/design.md §2), established by the constructor:
 * - every row of A and of C has unit 2-norm (the row and its right-hand side
 *   are divided by the row's norm), so a residual bᵢ − aᵢᵀx is a distance;
 * - every entry is finite.
 *
 * A with no rows is allowed (then P is the affine subspace C x = d, or all of
 * Rᵈ). The H-rep need not be irredundant; the backends return irredundant
 * ones.
 */
class HPolytope final : public ConvexSet {
 public:
  /** { x : A x ≤ b }. The matrices are taken by value because they are
   * stored: pass temporaries (or std::move) and nothing is copied.
   * @throws std::invalid_argument if A has no columns, sizes disagree, an
   * entry is NaN/Inf, or a row of A is zero (the message names the row). */
  HPolytope(Eigen::MatrixXd A, Eigen::VectorXd b);

  /** { x : A x ≤ b, C x = d }; C must have as many columns as A (a 0 × 0 C
   * means no equalities).
   * @throws std::invalid_argument as above, for C and d too. */
  HPolytope(Eigen::MatrixXd A, Eigen::VectorXd b, Eigen::MatrixXd C, Eigen::VectorXd d);

  /** The axis-aligned box { x : lower ≤ x ≤ upper }.
   * @throws std::invalid_argument if sizes differ, entries are not finite or
   * lower > upper somewhere. */
  static HPolytope MakeBox(const Eigen::Ref<const Eigen::VectorXd>& lower,
                           const Eigen::Ref<const Eigen::VectorXd>& upper);

  /** An empty set in Rᵈ (x₁ ≤ −1 and −x₁ ≤ −1). */
  static HPolytope MakeEmpty(int ambient_dimension);

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& b() const { return b_; }
  const Eigen::MatrixXd& C() const { return C_; }
  const Eigen::VectorXd& d() const { return d_; }
  int num_inequalities() const { return static_cast<int>(A_.rows()); }
  int num_equalities() const { return static_cast<int>(C_.rows()); }

 protected:
  bool DoContains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const final;
  SupportResult DoSupport(const Eigen::Ref<const Eigen::VectorXd>& u) const final;
  bool DoIsEmpty() const final;
  bool DoIsBounded() const final;

 private:
  // Rows that are unit already (another HPolytope's): not normalised again,
  // which would move them by rounding.
  struct UnitRows {};
  HPolytope(UnitRows, Eigen::MatrixXd A, Eigen::VectorXd b, Eigen::MatrixXd C, Eigen::VectorXd d);
  friend HPolytope Intersection(const HPolytope& P, const HPolytope& Q);

  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::MatrixXd C_;
  Eigen::VectorXd d_;
};

}  // namespace actpoly
