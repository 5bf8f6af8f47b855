#pragma once

#include <Eigen/Core>
#include <vector>

#include "actpoly/backends/conversion.h"

namespace actpoly::internal {

/**
 * The irredundant description of P = { z ∈ Rᵏ : A z ≤ b } = conv(points) +
 * cone(rays) when both descriptions are known but may be redundant, and P is
 * full-dimensional in Rᵏ (rows of A unit-normalised, rays unit).
 *
 * - a row is a facet iff the generators on it span an affine set of
 *   dimension k − 1 (homogenised rank k); rows with equal incidence are one
 *   facet, the first is kept;
 * - with ρ the rank of the facet normals (ρ < k when P has lines), a point is
 *   kept iff its tight facets have rank ρ, a ray iff they have rank ρ − 1
 *   (extreme) or ρ (a line direction); generators with equal tight sets are
 *   one, the first is kept.
 * Non-redundancy thus follows from incidence, with no LP per row.
 */
struct CanonicalForm {
  std::vector<int> facet_rows;      ///< indices into the rows of A
  std::vector<int> vertex_columns;  ///< indices into the points
  std::vector<int> ray_columns;     ///< indices into the rays
  Incidence incidence;              ///< between the kept facets and kept generators
  double max_violation = 0.0;       ///< max over rows and generators of how far a generator lies outside
};

/** @param tol incidence tolerance, a distance (rays: a cosine). */
CanonicalForm Canonicalise(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& points,
                           const Eigen::MatrixXd& rays, double tol);

}  // namespace actpoly::internal
