#pragma once

#include <Eigen/Core>

namespace actpoly {

/** What a support query found. */
enum class SupportStatus {
  kFinite,     ///< the maximum is attained; `value` and `point` are set
  kUnbounded,  ///< uᵀx is unbounded above on the set
  kEmpty,      ///< the set is empty
  kFailed,     ///< the LP behind an H-rep support did not terminate; no answer
};

/** h(u) = max { uᵀx : x ∈ S } and a maximiser. */
struct SupportResult {
  SupportStatus status = SupportStatus::kEmpty;
  double value = 0.0;     ///< h(u) when status is kFinite
  Eigen::VectorXd point;  ///< a maximiser when status is kFinite
};

/**
 * A closed convex subset S of Rᵈ (d = ambient_dimension() ≥ 1).
 *
 * The public methods check their arguments (sizes, finiteness) and then call
 * the protected `DoXxx` of the representation.
 */
class ConvexSet {
 public:
  virtual ~ConvexSet() = default;

  /** d, the dimension of the space the set lives in (not the set's own
   * dimension, which may be lower). */
  int ambient_dimension() const { return ambient_dimension_; }

  /** Whether x ∈ S up to `tol`, a distance in the set's units (positive tol
   * is more permissive).
   * @throws std::invalid_argument if x has the wrong size or is not finite,
   * or tol is negative or not finite. */
  bool Contains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const;

  /** The support function h(u) = max uᵀx over S and a maximiser.
   * @throws std::invalid_argument if u has the wrong size or is not finite. */
  SupportResult Support(const Eigen::Ref<const Eigen::VectorXd>& u) const;

  /** Whether S = ∅. */
  bool IsEmpty() const { return DoIsEmpty(); }

  /** Whether S is bounded (the empty set is bounded). */
  bool IsBounded() const { return DoIsBounded(); }

 protected:
  /** @throws std::invalid_argument if ambient_dimension < 1. */
  explicit ConvexSet(int ambient_dimension);
  ConvexSet(const ConvexSet&) = default;
  ConvexSet& operator=(const ConvexSet&) = default;
  ConvexSet(ConvexSet&&) = default;
  ConvexSet& operator=(ConvexSet&&) = default;

  virtual bool DoContains(const Eigen::Ref<const Eigen::VectorXd>& x, double tol) const = 0;
  virtual SupportResult DoSupport(const Eigen::Ref<const Eigen::VectorXd>& u) const = 0;
  virtual bool DoIsEmpty() const = 0;
  virtual bool DoIsBounded() const = 0;

 private:
  int ambient_dimension_;
};

}  // namespace actpoly
