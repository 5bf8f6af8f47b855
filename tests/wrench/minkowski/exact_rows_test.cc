// The facet enumeration's integer arithmetic on random small-integer rows,
// against the definitions: a null vector is orthogonal to every row, ranks
// count independent rows, a residual is orthogonal to the rows before it
// (also within 1e-25 of their span, and zero in it).

#include "minkowski/exact_rows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace actpoly::internal::minkowski {
namespace {

Integer6 RandomRow(std::mt19937& rng) {
  std::uniform_int_distribution<int> entry(-4, 4);
  Integer6 r;
  for (mpz_class& v : r) v = entry(rng);
  return r;
}

TEST(ExactRowsTest, NullVectorIsOrthogonalToEveryRow) {
  std::mt19937 rng(3);
  int full = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::array<Integer6, 5> rows;
    for (Integer6& r : rows) r = RandomRow(rng);
    if (trial % 5 == 0) rows[4] = rows[0];  // rank four at most
    Integer6 n;
    const int rank = IntegerNullVector(rows, &n);
    EXPECT_EQ(rank, IntegerRank(std::vector<Integer6>(rows.begin(), rows.end())));
    if (trial % 5 == 0) {
      EXPECT_LT(rank, 5);
    }
    if (rank != 5) continue;
    ++full;
    for (const Integer6& r : rows) EXPECT_EQ(SignOfDot(n, r), 0);
    EXPECT_TRUE(std::any_of(n.begin(), n.end(), [](const mpz_class& v) { return v != 0; }));
  }
  EXPECT_GT(full, 300);
}

TEST(ExactRowsTest, ResidualIsOrthogonalToTheRowsBefore) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Integer6> rows;
    for (int k = 0; k < 1 + trial % 4; ++k) rows.push_back(RandomRow(rng));
    Integer6 r = RandomRow(rng);
    const Integer6 part = r;  // r's part off the rows' span, up to their multiples
    if (trial % 7 == 0) {
      for (int k = 0; k < 6; ++k) r[k] = 3 * rows[0][k] - 2 * rows.back()[k];  // in their span
    }
    if (trial % 7 == 1) {
      // Within 1e-25 of their span: beyond quadruple precision, so rational.
      const mpz_class big("10000000000000000000000000");
      for (int k = 0; k < 6; ++k) r[k] = big * (3 * rows[0][k] - 2 * rows.back()[k]) + r[k];
    }
    if (IntegerRank(rows) != static_cast<int>(rows.size())) continue;
    std::vector<Integer6> all = rows;
    all.push_back(r);
    const Eigen::Matrix<double, 6, 1> w = ResidualDirection(rows, r);
    if (IntegerRank(all) != static_cast<int>(all.size())) {
      EXPECT_TRUE(w.isZero());
      continue;
    }
    EXPECT_NEAR(w.norm(), 1.0, 1e-15);
    for (const Integer6& row : rows) {
      Eigen::Matrix<double, 6, 1> d;
      for (int k = 0; k < 6; ++k) d[k] = row[k].get_d();
      EXPECT_NEAR(w.dot(d), 0.0, 1e-13 * d.norm());
    }
    Eigen::Matrix<double, 6, 1> rd;
    for (int k = 0; k < 6; ++k) rd[k] = part[k].get_d();
    EXPECT_GT(w.dot(rd), 0.0);
  }
}

TEST(ExactRowsTest, PositiveMultipleKeepsDirectionAndSigns) {
  std::array<mpq_class, 6> x{mpq_class(1, 3), mpq_class(-2, 5), mpq_class(0),
                             mpq_class(3, 4), mpq_class(6, 9),  mpq_class(-1, 6)};
  const Integer6 n = PositiveIntegerMultiple(x);
  // 60 · x = (20, −24, 0, 45, 40, −10), whose entries share no factor.
  const Integer6 expected{20, -24, 0, 45, 40, -10};
  EXPECT_EQ(n, expected);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
