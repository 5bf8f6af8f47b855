#pragma once

// One summand's faces decided exactly from its inequalities: the rows
// A x ≤ b are doubles, taken as the rationals they are, and the vertices are
// their exact intersections, so that points on a face lie on it exactly (the
// rounded vertices of a conversion do not: a quadrilateral's four corners
// are then a sliver's). The facet enumeration (facet_enumeration.h) builds
// on these.

#include <gmpxx.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "face_key.h"

namespace actpoly::internal::minkowski {

/** A rational point N / D, D > 0. */
struct HomogeneousPoint {
  std::array<mpz_class, 3> N;
  mpz_class D;
};

/** A face of dimension ≥ 1: its vertices, and vertices whose differences
 * span it (span[1..dim] − span[0], independent). */
struct ExactFace {
  Mask points = 0;
  int dim = 0;
  std::array<int, 4> span{};
};

/**
 * The faces of Q = {x ∈ R³ : A x ≤ b}, exact: its vertices as rationals (and
 * the nearest doubles), and every face of dimension ≥ 1 — edges, 2-faces and
 * Q itself — as a vertex set. `full` is false when Q is not a bounded
 * polytope of dimension three with at most 64 vertices and 64 rows (the
 * enumeration then does not apply).
 */
struct ExactSummand {
  bool full = false;
  std::vector<HomogeneousPoint> exact;
  Eigen::Matrix3Xd points;
  Mask all = 0;
  std::vector<ExactFace> faces;
  /** The dimension of the face with vertex set m; −1 when m is no face. */
  int FaceDimension(Mask m) const;
};

ExactSummand ExactSummandFaces(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

}  // namespace actpoly::internal::minkowski
