#pragma once

#include <Eigen/Core>
#include <vector>

#include "actpoly/geometry/h_polytope.h"

namespace actpoly {

/**
 * An H-rep prepared for many membership queries, x ∈ P, with the answers of
 * HPolytope::Contains. Queries are made in whitened coordinates
 * y = T(x − c) about a reference point c (T from the second moment of P's
 * polar points when c is strictly inside, so that P is about equally wide in
 * y in every direction; T = I otherwise), where each row reads
 * a_jᵀx − b_j = n_j(û_jᵀy + β_j) with ‖û_j‖ = 1. The rows are grouped by
 * direction into about √m clusters (k-means on the û_j, deterministic), and
 * each cluster's rows again into about √|K| sub-clusters. Every group G keeps
 * its mean direction ā_G, its radius ε_G = max_{j∈G} ‖û_j − ā_G‖ and
 * β_G = max_{j∈G} β_j, so that
 *
 *   û_jᵀy + β_j ≤ ā_Gᵀy + ε_G ‖y‖ + β_G   for every j ∈ G.
 *
 * A query inside the ball ‖y‖ < min_j −β_j (inside every row) stops at once.
 * Any other evaluates every cluster's bound, the sub-cluster bounds only of the
 * clusters whose bound does not clear the tolerance (the one with the largest
 * bound first, so a point outside usually stops at once), and the rows, in
 * double, only of the sub-clusters whose bound does not clear it either. The
 * bounds are evaluated in float, eight at a time, with their rounding
 * accounted for; groups are padded with members that never bind so that every
 * evaluation is whole vector registers (AVX2 where the machine has it,
 * chosen at load time, SSE2 otherwise: the same operations lane by lane). Any
 * c gives the same answers; a c deep inside P (for an FWP, the static wrench
 * of the nominal stance) gives fast ones. Building costs about 20 k-means
 * passes over the rows.
 */
/** A ContainmentIndex query's scratch: a thread keeps one and passes it to
 * its queries, which then allocate nothing once it has grown to the index's
 * size. Never shared between threads at once. */
struct ContainmentWorkspace {
  Eigen::VectorXd point, y, slack;
  Eigen::VectorXf query, bounds;
  std::vector<int> found;  // groups that do not clear, level by level
};

class ContainmentIndex {
 public:
  /** @param clusters the number of clusters; 0 chooses about √m.
   * @throws std::invalid_argument if reference is not in P's space or not
   *   finite, or clusters < 0. */
  ContainmentIndex(const HPolytope& P, const Eigen::Ref<const Eigen::VectorXd>& reference, int clusters = 0);

  /** Whether every inequality holds within tol and every equality within
   * tol, as HPolytope::Contains. @throws std::invalid_argument for a wrong
   * size or a non-finite x. */
  [[nodiscard]] bool Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const;
  /** The same in the caller's scratch: a loop of queries pays no allocation. */
  [[nodiscard]] bool Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol,
                              ContainmentWorkspace& workspace) const;

  /** Contains for each column of X (ambient dimension × n). */
  [[nodiscard]] std::vector<bool> ContainsBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, double tol) const;

  int ambient_dimension() const { return static_cast<int>(reference_.size()); }
  int num_clusters() const { return num_clusters_; }

 private:
  /** A level's groups, one row (ā_Gᵀ, ε_G, β_G) each, in float: G's bound
   * is the row's product with (y, ‖y‖, 1). */
  struct Groups {
    Eigen::MatrixXf bounds;
    std::vector<int> first;  // group G's members (sub-clusters or rows) are first[G] … first[G+1] − 1
  };
  bool ContainsChecked(const Eigen::Ref<const Eigen::VectorXd>& x, double tol, ContainmentWorkspace& workspace) const;

  Eigen::MatrixXd rows_;  // (A, −b), sub-cluster by sub-cluster, padded: a row's product with (x, 1) is a_jᵀx − b_j
  Groups clusters_, subclusters_;
  Eigen::MatrixXd C_;
  Eigen::VectorXd d_;
  Eigen::VectorXd reference_;
  Eigen::MatrixXd whiten_;  // (T, −Tc), padded with zero rows: y = (T, −Tc)(x, 1)
  double whiten_scale_;     // max |T_ik|
  int num_clusters_;        // the rest of clusters_ is padding
  double widest_;           // max n_j
  double inner_radius_;     // min −β_j: the ball ‖y‖ < it is inside every row (empty when c is not inside)
  double scale_;            // max(1, max |β_j|, max |T_ik| ‖c‖∞): the size of the rounding guards
};

}  // namespace actpoly
