#pragma once

#include <Eigen/Core>

#include "actpoly/geometry/linear_program.h"

namespace actpoly::testing {

/** max cᵀx s.t. A x ≤ b, C x = d, x free, by GLPK's primal simplex: the
 * reference our LP is tested against and the baseline it is benchmarked
 * against. The same result type as SolveLinearProgram. */
LinearProgramResult SolveWithGlpk(const Eigen::VectorXd& c, const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                  const Eigen::MatrixXd& C, const Eigen::VectorXd& d);

}  // namespace actpoly::testing
