#pragma once

#include <Eigen/Core>

#include "actpoly/geometry/convex_set.h"
#include "actpoly/geometry/h_polytope.h"

/** @file Set comparisons for results of different backends. */

namespace actpoly::testing {

/** Whether the columns of X and Y are the same set up to `tol` (each column
 * of one has a column of the other within tol, and the counts agree). */
bool SameColumnSet(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, double tol);

/** Whether two convex sets are the same set: their support functions agree
 * (both unbounded, or within tol) in `directions` seeded random directions. */
bool SameSupport(const ConvexSet& P, const ConvexSet& Q, int directions, unsigned seed,
                 double tol);  // tol relative to max(1, |h|)

/** Whether two irredundant H-reps have the same rows [aᵀ b] as a set and the
 * same number of equalities. */
bool SameFacets(const HPolytope& P, const HPolytope& Q, double tol);

}  // namespace actpoly::testing
