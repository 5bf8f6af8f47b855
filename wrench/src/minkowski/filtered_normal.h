#pragma once

// The normal of five integer rows for exact sign decisions, each sign n·w
// taken from the floating normal when it clears its error bound, else from
// their null vector in double-double arithmetic (about 106 bits), else
// from the exact null vector. Ties of the data (n·w = 0) need the
// integers, and the choices of faces on one hyperplane share its exact
// normal (KnownNormals): one found already spares the double-double one.

#include <Eigen/Core>
#include <array>
#include <cmath>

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

/** The five rows' null vector in doubles, as the caller made it. */
struct FloatNormal {
  /** The direction the signs are taken from (and n oriented by), and its
   * error per unit length of the vectors compared with it (≥ 1: it
   * decides nothing). Within a facet, where the rows include a unit row
   * standing for the facet's normal, it is the ridge's normal, a multiple
   * of the rows' null vector on the facet's directions. */
  Eigen::Matrix<double, 6, 1> unit;
  double error = INFINITY;
  /** The rows' null vector's direction, to find a known one by, and its
   * error (each entry). */
  Eigen::Matrix<double, 6, 1> lookup;
  double lookup_error = INFINITY;
  /** Whether the conditioning proves the rows independent. */
  bool independent = false;
};

/** The null vector n of five rows (integers and their double-double
 * forms, which must stay alive), oriented as the floating one where that
 * decides anything. Each sign n·w is taken at the first of three levels
 * that clears its error bound: the floating normal, the double-double one
 * (made when first needed) and the exact one (found among the `known`
 * normals, or made and kept there). `margin` scales the bounds (a test
 * raises it to send more signs to the slower levels, which must not change
 * them). */
class FilteredNormal {
 public:
  FilteredNormal(const std::array<const Integer6*, 5>& rows, const std::array<const DoubleDouble6*, 5>& approx,
                 const FloatNormal& floating, KnownNormals& known, double margin = 1.0);

  /** Whether the rows are independent (exactly). */
  bool Independent();

  /** The sign of n·w, w given as integers and in double-double. */
  int Sign(const Integer6& w, const DoubleDouble6& approx);

  /** Whether a decision needed the integers. */
  bool used_integers() const { return rank_ >= 0; }

  /** n's direction, to double precision (the rows independent). */
  Eigen::Matrix<double, 6, 1> Unit();

 private:
  /** Makes the double-double normal (once): the floating one corrected
   * by its residuals on the rows, with a bound on its angle to the exact
   * one from the rows' least singular value. */
  void Refine();
  /** Finds or makes the exact null vector (exact_, with orientation_
   * making it n's sign), or learns the rows' rank is less than five. */
  void Exact();
  /** Makes the double-double normal (once); whether it was made, the rows
   * proved independent. */
  bool Refined();
  /** The double-double normal's direction in doubles. */
  Eigen::Matrix<double, 6, 1> Approximate() const;
  /** +1 or −1: the sign making a direction n's. */
  int OrientationOf(const Eigen::Matrix<double, 6, 1>& unit) const;

  std::array<const Integer6*, 5> rows_;
  std::array<const DoubleDouble6*, 5> approx_;
  FloatNormal floating_;
  KnownNormals& known_;
  double margin_;
  bool looked_up_ = false;  // among the known normals, by the floating one
  bool refined_ = false;
  DoubleDouble6 n_{};        // oriented as floating_ where that decides
  double length_ = 0.0;      // |n|, roughly
  double least_ = 0.0;       // ≤ the exact unit rows' least singular value (0: not proved)
  double error_ = INFINITY;  // ≥ the sine of n's angle to the exact null vector
  const Integer6* exact_ = nullptr;
  int orientation_ = 1;
  int rank_ = -1;  // of the rows, once known exactly
};

}  // namespace actpoly::internal::minkowski
