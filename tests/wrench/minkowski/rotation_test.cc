#include "minkowski/rotation.h"

#include <gtest/gtest.h>

#include "summands.h"

namespace actpoly::internal::minkowski {
namespace {

// The unit square as the sum of two segments, in the plane.
SummandSet Square() {
  return testing::Set({testing::Segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)),
                       testing::Segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1))},
                      2);
}

TEST(RotationTest, RotatingAboutACornerReachesTheNextEdge) {
  SummandSet square = Square();
  // From the right edge's normal about its top corner, outward (r = +y):
  // the top edge, whose normal is +y.
  const Vec6 u = Vec6::Unit(0), r = Vec6::Unit(1);
  FaceKey corner;
  corner.masks[0] = 0b10;  // x = 1
  corner.masks[1] = 0b10;  // y = 1
  FaceKey reached;
  const Vec6 next = Rotate(square, u, r, corner, &reached);
  EXPECT_TRUE(next.isApprox(Vec6::Unit(1), 1e-12)) << next.transpose();
  EXPECT_EQ(reached.masks[0], Mask{0b11});  // the whole x segment
  EXPECT_EQ(reached.masks[1], Mask{0b10});
  // Rotating about the whole sum finds no vertex to tie.
  FaceKey all;
  all.masks[0] = all.masks[1] = 0b11;
  EXPECT_TRUE(Rotate(square, u, r, all).isZero());
}

TEST(RotationTest, AGenericDirectionIsLiftedToAFacet) {
  SummandSet square = Square();
  Vec6 u = Vec6::Zero();
  u.head<2>() = Eigen::Vector2d(0.8, 0.6);  // supported by the corner (1, 1) only
  ASSERT_TRUE(LiftToFacet(square, 2, u));
  // Now an edge's normal: ±x or ±y, and of unit length.
  EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(u[0]) + std::abs(u[1]), 1.0, 1e-12);
  const FaceKey S = square.Support(u);
  EXPECT_EQ(square.FaceDimensionSum(S), 1);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
