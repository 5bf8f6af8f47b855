#pragma once

#include <Eigen/Core>

#include "actpoly/geometry/convex_set.h"

namespace actpoly {

/**
 * A polyhedron in V-representation, P = conv(V) + cone(R) ⊂ Rᵈ, with the
 * points V and the rays R stored as columns (d × n and d × r).
 *
 * Invariants: entries finite; every ray has unit 2-norm. A V-rep with no
 * points is the empty set, and then has no rays either. The V-rep need not be
 * irredundant (interior points and duplicates are allowed); the backends
 * return irredundant ones.
 */
class VPolytope final : public ConvexSet {
 public:
  /** conv(V). `vertices` is d × n; n = 0 gives the empty set in Rᵈ. Taken
   * by value because it is stored: pass a temporary and nothing is copied.
   * @throws std::invalid_argument if d = 0 or an entry is NaN/Inf. */
  explicit VPolytope(Eigen::MatrixXd vertices);

  /** conv(V) + cone(R) (a 0 × 0 R means no rays).
   * @throws std::invalid_argument if d = 0, the row counts differ, an entry
   * is NaN/Inf, a ray is zero (named by its column), or there are rays but no
   * points. */
  VPolytope(Eigen::MatrixXd vertices, Eigen::MatrixXd rays);

  /** The empty set in Rᵈ. */
  static VPolytope MakeEmpty(int ambient_dimension);

  /** The points V as columns (all vertices once the V-rep is irredundant). */
  const Eigen::MatrixXd& vertices() const { return vertices_; }
  /** The rays R as unit columns. */
  const Eigen::MatrixXd& rays() const { return rays_; }
  int num_vertices() const { return static_cast<int>(vertices_.cols()); }
  int num_rays() const { return static_cast<int>(rays_.cols()); }

 protected:
  bool DoContains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const final;
  SupportResult DoSupport(const Eigen::Ref<const Eigen::VectorXd>& u) const final;
  bool DoIsEmpty() const final { return vertices_.cols() == 0; }
  bool DoIsBounded() const final { return rays_.cols() == 0; }

 private:
  Eigen::MatrixXd vertices_;
  Eigen::MatrixXd rays_;
};

}  // namespace actpoly
