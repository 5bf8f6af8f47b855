#pragma once

// The normal of five integer rows for exact sign decisions: their null
// vector in double-double arithmetic (about 106 bits), each sign n·w taken
// from it when it clears an error bound, else from the exact null vector,
// when first needed found among those known or made (KnownNormals). The choices of faces that floating point cannot
// settle have rows nearly dependent or points nearly on the hyperplane;
// double-double settles most, exact ties (n·w = 0) need the integers.

#include <Eigen/Core>
#include <array>

#include "exact_rows.h"
#include "known_normals.h"

namespace actpoly::internal::minkowski {

/** A lower bound on the least singular value of the upper triangular R
 * (1 / ‖R⁻¹‖_F): the conditioning of the unit rows it factors, to which a
 * null vector's error is relative (a row's residual against those before
 * it can far exceed it). */
double LeastSingularValueBound(const Eigen::Matrix<double, 5, 5>& R);

/** hi + lo, |lo| ≤ ulp(hi) / 2. */
struct DoubleDouble {
  double hi = 0.0, lo = 0.0;
};
using DoubleDouble6 = std::array<DoubleDouble, 6>;

/** A positive multiple of v in double-double: each entry's leading 106
 * bits, all scaled by the same power of two. Entry by entry, as floating
 * point rounds: a row's small entries (a moment arm's 1e-9 in a force's
 * units) keep their own precision. */
DoubleDouble6 ToDoubleDouble(const Integer6& v);

/** The null vector n of five rows (integers and their double-double
 * forms, which must stay alive), of either sign, fixed once made; its
 * exact form is found in or kept in `known`. `margin` scales the error
 * bound (a test raises it to send more signs to the integers, which must
 * not change them). */
class FilteredNormal {
 public:
  FilteredNormal(const std::array<const Integer6*, 5>& rows, const std::array<const DoubleDouble6*, 5>& approx,
                 KnownNormals& known, double margin = 1.0);

  /** Whether the rows are independent (exactly). */
  bool Independent();

  /** The sign of n·w, w given as integers and in double-double. */
  int Sign(const Integer6& w, const DoubleDouble6& approx);

  /** Whether a decision needed the integers. */
  bool used_integers() const { return rank_ >= 0; }

  /** n's direction, to double precision (the rows independent). */
  Eigen::Matrix<double, 6, 1> Unit();

 private:
  /** Finds or makes the exact null vector (exact_, with orientation_
   * making it the double-double one's sign), or learns the rows' rank is
   * less than five. */
  void Exact();
  /** The double-double normal's direction in doubles. */
  Eigen::Matrix<double, 6, 1> Approximate() const;

  std::array<const Integer6*, 5> rows_;
  KnownNormals& known_;
  double margin_;
  DoubleDouble6 n_{};
  double length_ = 0.0;      // |n|, roughly
  double conditioning_ = 0;  // LeastSingularValueBound of the unit rows
  const Integer6* exact_ = nullptr;
  int orientation_ = 1;
  int rank_ = -1;  // of the rows, once known exactly
};

}  // namespace actpoly::internal::minkowski
