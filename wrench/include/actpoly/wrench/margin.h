#pragma once

// A wrench against an H-rep: membership of a batch, the margin, the
// scaling along a direction (docs/design.md §1).

#include <vector>

#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/required_wrench.h"

namespace actpoly {

/** Whether each column of W (6 × n wrenches) satisfies every inequality and
 * equality of P within tol: one matrix product for the batch. */
std::vector<bool> ContainsBatch(const HPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& W, double tol);

/** The margin of a wrench in an H-rep (docs/design.md §1). */
struct WrenchMargin {
  /** min_j (b_j − a_jᵀw)/‖a_j‖ in the scaled metric [f ; m/L]: the distance
   * to the boundary (N), positive inside, negative outside; −∞ when w
   * violates an equality of a lower-dimensional set by more than tol. */
  double margin = 0.0;
  int closest_facet = -1;            ///< the row j attaining it
  double characteristic_length = 0;  ///< the L used
};

/** @throws std::invalid_argument for L ≤ 0 or a polytope not in R⁶. */
WrenchMargin Margin(const HPolytope& P, const Wrench& w, double characteristic_length = kDefaultCharacteristicLength,
                    double tol = kRelativeQueryTolerance);

/** The largest s ≥ 0 with s·d ∈ P ("how much more can I push along d"):
 * +∞ when the ray stays inside, −1 when 0 ∉ P. */
double MaxScaling(const HPolytope& P, const Wrench& d, double tol = kRelativeQueryTolerance);

}  // namespace actpoly
