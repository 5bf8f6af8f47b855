#pragma once

#include <Eigen/Core>

#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/v_polytope.h"

/** @file
 * Free functions on polytopes: affine image and preimage, intersection and
 * Cartesian products. Support, containment, emptiness and boundedness are
 * members of ConvexSet.
 */

namespace actpoly {

/** { M x + t : x ∈ P } for P ⊂ Rᵈ and M of size m × d: the points map to
 * M v + t, the rays to M r (rays mapped to zero are dropped).
 * @throws std::invalid_argument if sizes disagree or entries are not finite. */
VPolytope AffineImage(const VPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& M,
                      const Eigen::Ref<const Eigen::VectorXd>& t);

/** { x ∈ Rᵈ : M x + t ∈ P } for P ⊂ Rᵐ and M of size m × d:
 * A M x ≤ b − A t, C M x = d − C t. A row that M maps to zero is dropped when
 * it holds for every x and makes the result empty otherwise.
 * @throws std::invalid_argument if sizes disagree or entries are not finite. */
HPolytope AffinePreimage(const HPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& M,
                         const Eigen::Ref<const Eigen::VectorXd>& t);

/** P ∩ Q, by stacking the H-reps (their unit rows as they are).
 * @throws std::invalid_argument if the ambient dimensions differ. */
HPolytope Intersection(const HPolytope& P, const HPolytope& Q);

/** P × Q ⊂ Rᵖ⁺ᵠ in H-rep (block-diagonal rows). */
HPolytope CartesianProduct(const HPolytope& P, const HPolytope& Q);

/** P × Q ⊂ Rᵖ⁺ᵠ in V-rep: every pair of points, and the rays of each factor. */
VPolytope CartesianProduct(const VPolytope& P, const VPolytope& Q);

}  // namespace actpoly
