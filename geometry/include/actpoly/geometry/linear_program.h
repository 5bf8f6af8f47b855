#pragma once

#include <Eigen/Core>

namespace actpoly {

/** How a linear program ended. */
enum class LpStatus {
  kOptimal,         ///< x is a maximiser
  kInfeasible,      ///< no x satisfies the constraints (within tolerance)
  kUnbounded,       ///< cᵀx is unbounded above on the feasible set
  kIterationLimit,  ///< rounding kept the simplex from terminating; no answer
};

struct LinearProgramResult {
  LpStatus status = LpStatus::kInfeasible;
  double value = 0.0;  ///< cᵀx at the optimum
  Eigen::VectorXd x;   ///< the optimum when status is kOptimal
};

/**
 * max cᵀx subject to A x ≤ b, C x = d, x ∈ Rⁿ free, by a dense two-phase
 * simplex method: Bland's rule for the entering column, Harris' two-pass
 * ratio test for the leaving row, an iteration cap against cycling. Meant for
 * the small problems of geometry (tens of variables, hundreds of rows).
 *
 * @param tol feasibility and optimality tolerance, relative to
 *   max(1, ‖b‖∞, ‖d‖∞) (see kRelativeLpTolerance).
 * @throws std::invalid_argument if sizes disagree or an entry is not finite.
 */
[[nodiscard]] LinearProgramResult SolveLinearProgram(const Eigen::Ref<const Eigen::VectorXd>& c,
                                                     const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                     const Eigen::Ref<const Eigen::VectorXd>& b,
                                                     const Eigen::Ref<const Eigen::MatrixXd>& C,
                                                     const Eigen::Ref<const Eigen::VectorXd>& d, double tol);

}  // namespace actpoly
