#pragma once

#include <Eigen/Core>
#include <vector>

#include "actpoly/geometry/h_polytope.h"

namespace actpoly {

/**
 * An H-rep prepared for many membership queries, x ∈ P, with the answers of
 * HPolytope::Contains. The rows are grouped by direction into clusters K
 * (k-means on the unit normals, deterministic), and each cluster's rows
 * again into about √|K| sub-clusters. Every group G (cluster or
 * sub-cluster) keeps its mean direction ā_G, its radius
 * ε_G = max_{j∈G} ‖a_j − ā_G‖ and β_G = max_{j∈G} (a_jᵀc − b_j) for a
 * reference point c. Since
 *
 *   a_jᵀx − b_j ≤ ā_Gᵀ(x − c) + ε_G ‖x − c‖ + β_G   for every j ∈ G,
 *
 * a query evaluates one bound per cluster, the sub-cluster bounds only of the
 * clusters whose bound does not clear the tolerance (the one with the largest
 * bound first, so a point outside usually stops at once), and the rows only
 * of the sub-clusters whose bound does not clear it either. Any c gives the
 * same answers; a c deep inside P (for an FWP, the static wrench of the
 * nominal stance) gives fast ones. Building costs about 20 k-means passes
 * over the rows.
 */
class ContainmentIndex {
 public:
  /** @param clusters the number of clusters; 0 chooses about 2√m.
   * @throws std::invalid_argument if reference is not in P's space or not
   *   finite, or clusters < 0. */
  ContainmentIndex(const HPolytope& P, const Eigen::Ref<const Eigen::VectorXd>& reference, int clusters = 0);

  /** Whether every inequality holds within tol and every equality within
   * tol, as HPolytope::Contains. @throws std::invalid_argument for a wrong
   * size or a non-finite x. */
  [[nodiscard]] bool Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const;

  /** Contains for each column of X (ambient dimension × n). */
  [[nodiscard]] std::vector<bool> ContainsBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, double tol) const;

  int ambient_dimension() const { return static_cast<int>(reference_.size()); }
  int num_clusters() const { return static_cast<int>(clusters_.radius.size()); }

 private:
  /** The bounds of a level's groups: ā_G, ε_G, β_G, one row each. */
  struct Groups {
    Eigen::MatrixXd centres;
    Eigen::VectorXd radius, offset;
    std::vector<int> first;  // group G's members (sub-clusters or rows) are first[G] … first[G+1] − 1
  };
  bool ContainsChecked(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const;

  Eigen::MatrixXd A_;  // the inequalities, sub-cluster by sub-cluster
  Eigen::VectorXd b_;
  Groups clusters_, subclusters_;
  Eigen::MatrixXd C_;
  Eigen::VectorXd d_;
  Eigen::VectorXd reference_;
  double scale_;                // max(1, ‖b‖∞, ‖c‖∞): the size of the rounding guard
};

}  // namespace actpoly
