// The filtered normal's signs against the exact ones, on rows nearly
// dependent in pairs (by 1e-6 to 1e-15, as near-symmetric legs make them)
// and on vectors on the hyperplane and off it by 1e-6 to 1e-24: the same
// sign for each (up to the normal's orientation, one for all), with the
// floating level deciding nothing, or deciding where it can.

#include "minkowski/filtered_normal.h"

#include <gtest/gtest.h>

#include <random>

namespace actpoly::internal::minkowski {
namespace {

/** A random integer vector, entries up to 2^bits, times 2^shift. */
Integer6 RandomVector(std::mt19937_64& rng, int bits, int shift) {
  std::uniform_int_distribution<long long> entry(-(1LL << bits), 1LL << bits);
  Integer6 v;
  for (mpz_class& x : v) {
    x = static_cast<long>(entry(rng));
    x <<= shift;
  }
  return v;
}

Integer6 Combination(const std::array<Integer6, 5>& rows, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> coefficient(-3, 3);
  Integer6 w;
  for (mpz_class& x : w) x = 0;
  for (const Integer6& row : rows) {
    const int c = coefficient(rng);
    for (int k = 0; k < 6; ++k) w[k] += c * row[k];
  }
  return w;
}

TEST(FilteredNormalTest, SignsAreTheExactOnesOnNearlyDependentRows) {
  std::mt19937_64 rng(11);
  int decided_without_integers = 0, ties = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Rows of about 2^100; rows 1 and 3 are rows 0 and 2 moved by 2^-gap
    // of that.
    const int gap = 20 + trial % 30;
    std::array<Integer6, 5> rows;
    for (Integer6& row : rows) row = RandomVector(rng, 40, 60);
    const Integer6 move1 = RandomVector(rng, 20, 80 - gap), move3 = RandomVector(rng, 20, 80 - gap);
    for (int k = 0; k < 6; ++k) {
      rows[1][k] = rows[0][k] + move1[k];
      rows[3][k] = rows[2][k] + move3[k];
    }
    Integer6 exact;
    ASSERT_EQ(IntegerNullVector(rows, &exact), 5);
    std::array<DoubleDouble6, 5> approx;
    std::array<const Integer6*, 5> row_pointers;
    std::array<const DoubleDouble6*, 5> approx_pointers;
    for (int r = 0; r < 5; ++r) {
      approx[r] = ToDoubleDouble(rows[r]);
      row_pointers[r] = &rows[r];
      approx_pointers[r] = &approx[r];
    }
    // The floating normal: the exact one rounded, with its true error
    // (2⁻⁵² per entry), or none.
    const Eigen::Matrix<double, 6, 1> unit = UnitDirection(exact);
    const FloatNormal floating = trial % 2 ? FloatNormal{unit, 1e-15, unit, 1e-15, true} : FloatNormal{};
    KnownNormals known;
    FilteredNormal n(row_pointers, approx_pointers, floating, known);
    ASSERT_TRUE(n.Independent());
    int orientation = 0;
    for (int j = 0; j < 20; ++j) {
      // On the hyperplane, or moved off it by about 2^-offset of its size.
      Integer6 w = Combination(rows, rng);
      if (const int offset = 20 * ((j + 1) % 5); offset > 0) {
        const Integer6 off = RandomVector(rng, 20, 80 - offset);
        for (int k = 0; k < 6; ++k) w[k] += off[k];
      }
      const int truth = SignOfDot(exact, w);
      const int sign = n.Sign(w, ToDoubleDouble(w));
      if (j == 2) decided_without_integers += !n.used_integers();
      if (truth == 0) {
        EXPECT_EQ(sign, 0) << "trial " << trial << ", vector " << j;
        ++ties;
        continue;
      }
      if (orientation == 0) orientation = sign * truth;
      EXPECT_EQ(sign, orientation * truth) << "trial " << trial << ", vector " << j;
    }
  }
  EXPECT_GT(ties, 100);
  // Off the hyperplane by 1e-6, 1e-12 and 1e-18, floating point and double-double
  // decide most signs.
  EXPECT_GT(decided_without_integers, 100);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
