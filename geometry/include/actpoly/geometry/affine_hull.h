#pragma once

#include <Eigen/Core>

#include "actpoly/geometry/v_polytope.h"

namespace actpoly {

/**
 * The affine hull of a set: { point + basis z : z ∈ Rᵏ } with an orthonormal
 * d × k basis, and the same subspace as equalities { x : C x = d } with
 * orthonormal rows (d − k of them).
 */
struct AffineHull {
  Eigen::VectorXd point;
  Eigen::MatrixXd basis;
  Eigen::MatrixXd C;
  Eigen::VectorXd d;
  int dimension() const { return static_cast<int>(basis.cols()); }
};

/**
 * The affine hull of conv(V) + cone(R): through the first point, spanned by
 * the differences of the points and by the rays. A direction counts as spanned
 * when the data extend along it by more than `relative_tol` × DataScale.
 * @throws std::invalid_argument if P is empty or relative_tol is negative.
 */
AffineHull ComputeAffineHull(const VPolytope& P, double relative_tol);

}  // namespace actpoly
