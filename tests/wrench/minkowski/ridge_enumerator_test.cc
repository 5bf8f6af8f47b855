#include "minkowski/ridge_enumerator.h"

#include <gtest/gtest.h>

#include "summands.h"

namespace actpoly::internal::minkowski {
namespace {

// [0, e₁] + [0, e₁] + [0, e₂] is the rectangle [0, 2] × [0, 1]; its bottom
// edge has two summand faces along e₁ (not independent: a degenerate
// facet), and its ridges are the corners (0, 0) and (2, 0).
TEST(RidgeEnumeratorTest, ADegenerateEdgeHasItsTwoEndsAsRidges) {
  const PointSummand x = testing::Segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
  SummandSet set = testing::Set({x, x, testing::Segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1))}, 2);
  const Vec6 down = -Vec6::Unit(1);
  const FaceKey bottom = set.Support(down);
  ASSERT_EQ(set.FaceDimensionSum(bottom), 2);  // more than k − 1 = 1
  RidgeEnumerator enumerator;
  std::vector<Ridge> ridges;
  std::string why;
  ASSERT_TRUE(enumerator.Enumerate(set, 2, bottom, down, ridges, &why)) << why;
  ASSERT_EQ(ridges.size(), 2u);
  for (const Ridge& ridge : ridges) {
    const bool right = ridge.normal[0] > 0.0;
    EXPECT_TRUE(ridge.normal.isApprox(right ? Vec6::Unit(0) : Vec6(-Vec6::Unit(0)), 1e-12));
    const Mask end = right ? 0b10 : 0b01;
    EXPECT_EQ(ridge.face.masks[0], end);
    EXPECT_EQ(ridge.face.masks[1], end);
    EXPECT_EQ(ridge.face.masks[2], Mask{0b01});
  }
  EXPECT_NE(ridges[0].normal[0] > 0.0, ridges[1].normal[0] > 0.0);
  // The enumerator's scratch is reused: the same call again gives the same.
  std::vector<Ridge> again;
  ASSERT_TRUE(enumerator.Enumerate(set, 2, bottom, down, again, &why));
  EXPECT_EQ(again.size(), 2u);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
