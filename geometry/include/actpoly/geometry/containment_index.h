#pragma once

#include <Eigen/Core>
#include <vector>

#include "actpoly/geometry/h_polytope.h"

namespace actpoly {

/**
 * An H-rep prepared for many membership queries, x ∈ P, with the answers of
 * HPolytope::Contains. The rows are grouped by direction into clusters K
 * (k-means on the unit normals, deterministic); each cluster keeps its mean
 * direction ā_K, its radius ε_K = max_{j∈K} ‖a_j − ā_K‖ and
 * β_K = max_{j∈K} (a_jᵀc − b_j) for a reference point c. Since
 *
 *   a_jᵀx − b_j ≤ ā_Kᵀ(x − c) + ε_K ‖x − c‖ + β_K   for every j ∈ K,
 *
 * a query evaluates one bound per cluster and reads the rows only of the
 * clusters whose bound does not clear the tolerance — the one with the
 * largest bound first, so a point outside usually stops at once. Any c gives
 * the same answers; a c deep inside P (for an FWP, the static wrench of the
 * nominal stance) gives fast ones. Building costs about 10 k-means passes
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
  int num_clusters() const { return static_cast<int>(centres_.rows()); }

 private:
  bool ContainsChecked(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const;

  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor A_;                  // the inequalities, cluster by cluster
  Eigen::VectorXd b_;
  std::vector<int> first_row_;  // cluster K's rows are first_row_[K] … first_row_[K+1) − 1
  RowMajor centres_;            // ā_K
  Eigen::VectorXd radius_;      // ε_K
  Eigen::VectorXd offset_;      // β_K
  Eigen::MatrixXd C_;
  Eigen::VectorXd d_;
  Eigen::VectorXd reference_;
  double scale_;                // max(1, ‖b‖∞, ‖c‖∞): the size of the rounding guard
};

}  // namespace actpoly
