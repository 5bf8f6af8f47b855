// The known normals: one kept is found again for rows orthogonal to it
// (exactly) whose direction rounds alike, of either sign, and never for
// rows it is not orthogonal to, however close its direction.

#include "minkowski/known_normals.h"

#include <gtest/gtest.h>

namespace actpoly::internal::minkowski {
namespace {

/** Five independent rows orthogonal to (1, 2, 3, 0, 0, 0). */
std::array<Integer6, 5> RowsOrthogonalTo123() {
  std::array<Integer6, 5> rows;
  rows[0] = {2, -1, 0, 0, 0, 0};
  rows[1] = {3, 0, -1, 0, 0, 0};
  rows[2] = {0, 0, 0, 1, 0, 0};
  rows[3] = {0, 0, 0, 0, 1, 0};
  rows[4] = {0, 0, 0, 0, 0, 1};
  return rows;
}

std::array<const Integer6*, 5> Pointers(const std::array<Integer6, 5>& rows) {
  return {&rows[0], &rows[1], &rows[2], &rows[3], &rows[4]};
}

TEST(KnownNormalsTest, KeepsTheNormalPrimitiveAndFindsItForItsRows) {
  KnownNormals known;
  const Integer6 n = {6, 12, 18, 0, 0, 0};
  const Integer6& kept = known.Insert(n);
  EXPECT_EQ(kept, (Integer6{1, 2, 3, 0, 0, 0}));
  const std::array<Integer6, 5> rows = RowsOrthogonalTo123();
  EXPECT_EQ(known.Find(UnitDirection(n), 1e-15, Pointers(rows)), &kept);
  EXPECT_EQ(known.Find(-UnitDirection(n), 1e-15, Pointers(rows)), &kept);
}

TEST(KnownNormalsTest, ADirectionAHairAwayIsNotTakenForTheKeptOne) {
  KnownNormals known;
  // (10¹⁸, 2·10¹⁸, 3·10¹⁸ + 1): within 1e-18 of (1, 2, 3)'s direction, so
  // it rounds alike, but the rows orthogonal to (1, 2, 3) are not
  // orthogonal to it.
  const mpz_class big("1000000000000000000");
  const Integer6 near = {big, 2 * big, 3 * big + 1, 0, 0, 0};
  known.Insert(near);
  const std::array<Integer6, 5> rows = RowsOrthogonalTo123();
  EXPECT_EQ(known.Find(UnitDirection(Integer6{1, 2, 3, 0, 0, 0}), 1e-15, Pointers(rows)), nullptr);
  // Both are kept and told apart.
  const Integer6& exact = known.Insert(Integer6{1, 2, 3, 0, 0, 0});
  EXPECT_EQ(known.Find(UnitDirection(near), 1e-15, Pointers(rows)), &exact);
}

TEST(KnownNormalsTest, AnotherDirectionIsNotFound) {
  KnownNormals known;
  const Integer6 n = {1, 2, 3, 0, 0, 0};
  known.Insert(n);
  const std::array<Integer6, 5> rows = RowsOrthogonalTo123();
  EXPECT_EQ(known.Find(UnitDirection(Integer6{0, 0, 0, 1, 0, 0}), 1e-15, Pointers(rows)), nullptr);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
