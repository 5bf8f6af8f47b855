#pragma once

#include <Eigen/Core>
#include <vector>

#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/linear_program.h"

namespace actpoly {

/** The centre and radius of the largest ball inside { A x ≤ b } (the
 * Chebyshev centre; equalities are ignored), the radius capped at
 * max(1, DataScale(b)) so that unbounded sets have an answer too. A negative
 * radius means the inequalities have no solution (no point is within
 * −radius of satisfying them all). */
struct InscribedBall {
  LpStatus status = LpStatus::kInfeasible;  ///< kOptimal unless the LP failed
  Eigen::VectorXd centre;
  double radius = 0.0;
};

/** max r subject to aᵢᵀx + r ≤ bᵢ (rows unit), one LP. */
InscribedBall LargestInscribedBall(const HPolytope& P);

/** The inequalities of a nonempty P that hold with equality on all of P
 * (implicit equalities): bᵢ − min_P aᵢᵀx ≤ tol, one LP per row. Empty when
 * P has interior. @throws std::invalid_argument if tol is negative. */
std::vector<int> ImplicitEqualities(const HPolytope& P, double tol);

}  // namespace actpoly
