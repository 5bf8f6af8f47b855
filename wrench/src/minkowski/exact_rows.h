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

/** The primitive integer vector that is a positive multiple of x. */
Integer6 PositiveIntegerMultiple(const std::array<mpq_class, 6>& x);

/** The sign of a·b. */
int SignOfDot(const Integer6& a, const Integer6& b);

/** The rank of five rows and, when it is five, their null vector n (an
 * integer vector, of either sign). */
int IntegerNullVector(std::array<Integer6, 5> rows, Integer6* n);

/** The rank of `count` rows (at most six). */
int IntegerRank(const std::vector<Integer6>& rows);

/** n to the nearest doubles after scaling by a power of two (the entries
 * can exceed the double range), normalised. */
Eigen::Matrix<double, 6, 1> UnitDirection(const Integer6& n);

/** The part of row r orthogonal to `rows`, as a unit vector of doubles;
 * zero when r is exactly in their span. The rows are independent. Computed
 * in quadruple precision (113 bits, from each row's leading bits), which
 * leaves the direction exact to double precision unless r is within 1e-20
 * of their span, and in rational arithmetic then. */
Eigen::Matrix<double, 6, 1> ResidualDirection(const std::vector<Integer6>& rows, const Integer6& r);

}  // namespace actpoly::internal::minkowski
