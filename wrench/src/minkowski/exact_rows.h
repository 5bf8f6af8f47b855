#pragma once

// The rational arithmetic of the facet enumeration, on integer vectors:
// a rational vector scaled by a positive factor keeps its direction and its
// signs, so rows, normals and point differences are kept as primitive
// integer vectors and eliminated without fractions (Bareiss).

#include <gmpxx.h>

#include <Eigen/Core>
#include <array>
#include <vector>

namespace actpoly::internal::minkowski {

using Integer6 = std::array<mpz_class, 6>;

/** The sign of a·b. */
int SignOfDot(const Integer6& a, const Integer6& b);

/** The rank of five rows and, when it is five, their null vector n (an
 * integer vector, of either sign). */
int IntegerNullVector(std::array<Integer6, 5> rows, Integer6* n);

/** The rank of `count` rows (at most six). */
int IntegerRank(const std::vector<Integer6>& rows);

/** n's direction in doubles: each entry to its own 53 bits, all scaled by
 * the same power of two (the entries can exceed the double range), then
 * normalised. */
Eigen::Matrix<double, 6, 1> UnitDirection(const Integer6& n);

}  // namespace actpoly::internal::minkowski
