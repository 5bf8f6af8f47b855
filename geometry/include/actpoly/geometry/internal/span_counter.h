#pragma once

#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

namespace actpoly::internal {

/**
 * Counts the rank of a set of vectors added one at a time (modified
 * Gram–Schmidt). A vector adds to the rank when the part of it orthogonal to
 * the span so far is longer than `relative_tol` times its length. Up to
 * dimension 8 it works in inline storage and never allocates.
 */
class SpanCounter {
 public:
  SpanCounter(int dimension, double relative_tol);
  SpanCounter(const SpanCounter&) = delete;
  SpanCounter& operator=(const SpanCounter&) = delete;

  void Reset() { rank_ = 0; }
  /** Forgets the basis vectors from number `rank` on (rank ≤ rank()): the
   * span goes back to what it was after the first `rank` vectors that
   * added to it. */
  void Truncate(int rank) { rank_ = std::min(rank_, rank); }
  int rank() const { return rank_; }

  /** The q-th vector (q < rank()) of the orthonormal basis of the span. */
  const double* basis_vector(int q) const { return basis_ + static_cast<std::size_t>(q) * dimension_; }

  /** Extends the basis by unit vectors to the whole space; the vectors from
   * the old rank on are then an orthonormal basis of the orthogonal
   * complement of the span. */
  void CompleteBasis();

  /** Adds v (any Eigen vector expression of length dimension, or a pointer
   * to that many doubles); returns whether the rank grew. */
  template <typename Vector>
  bool Add(const Vector& v) {
    if (rank_ == dimension_) return false;
    for (int k = 0; k < dimension_; ++k) work_[k] = At(v, k);
    return AddWork();
  }

 private:
  template <typename Vector>
  static double At(const Vector& v, int k) {
    if constexpr (std::is_pointer_v<Vector>) {
      return v[k];
    } else {
      return v(k);
    }
  }
  bool AddWork();
  /** AddWork with the dimension fixed (kFixed > 0) or dimension_ (0). */
  template <int kFixed>
  bool AddWorkIn();

  static constexpr int kInline = 8;
  int dimension_;
  double tol_;
  int rank_ = 0;
  // Left uninitialised: every entry is written before it is read, and
  // zeroing them would cost more than many a whole use of the counter.
  std::array<double, kInline * kInline> inline_basis_;
  std::array<double, kInline> inline_work_;
  std::vector<double> heap_;
  double* basis_;
  double* work_;
};

}  // namespace actpoly::internal
