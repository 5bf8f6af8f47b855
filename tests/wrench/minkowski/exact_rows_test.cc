// The facet enumeration's integer arithmetic on random small-integer rows,
// against the definitions: a null vector is orthogonal to every row, ranks
// count independent rows.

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

// Rows of some 200 bits (as a wrench's lifted rows are), with one made a
// combination of others, or a multiple of one: the rank counts the
// independent rows (full rank is decided modulo a prime first).
TEST(ExactRowsTest, RankOfLargeRowsCountsIndependentOnes) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Integer6> rows(5);
    for (Integer6& r : rows) {
      r = RandomRow(rng);
      for (mpz_class& v : r) v = v * (mpz_class(1) << 200) + RandomRow(rng)[0] * (mpz_class(1) << 100) + 7;
    }
    const int count = 2 + trial % 4;
    rows.resize(count);
    EXPECT_EQ(IntegerRank(rows), count);
    // The last row a combination of the others (a multiple of the first
    // when there are two).
    Integer6& last = rows.back();
    for (int k = 0; k < 6; ++k) {
      last[k] = 3 * rows[0][k];
      for (int r = 1; r + 1 < count; ++r) last[k] -= (r + 1) * rows[r][k];
    }
    EXPECT_EQ(IntegerRank(rows), count - 1);
  }
}

}  // namespace
}  // namespace actpoly::internal::minkowski
