#include "actpoly/geometry/affine_hull.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

TEST(AffineHullTest, FindsTheDimensionOfFlatSets) {
  Eigen::MatrixXd square(3, 4);
  square << 0, 1, 0, 1, 0, 0, 1, 1, 2, 2, 2, 2;
  const AffineHull hull = ComputeAffineHull(VPolytope(square), kRelativeRankTolerance);
  EXPECT_EQ(hull.dimension(), 2);
  ASSERT_EQ(hull.C.rows(), 1);
  EXPECT_NEAR(std::abs(hull.C(0, 2)), 1.0, 1e-12);
  EXPECT_NEAR((hull.C * square).cwiseAbs().maxCoeff() - std::abs(hull.d(0)), 0.0, 1e-12);
}

TEST(AffineHullTest, RaysSpanDirections) {
  const AffineHull hull =
      ComputeAffineHull(VPolytope(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::UnitY()), kRelativeRankTolerance);
  EXPECT_EQ(hull.dimension(), 1);
  EXPECT_NEAR(std::abs(hull.basis(1, 0)), 1.0, 1e-12);
}

TEST(AffineHullTest, AThinSliverIsFullDimensional) {
  Eigen::MatrixXd V(3, 4);
  V << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1e-6;
  EXPECT_EQ(ComputeAffineHull(VPolytope(V), kRelativeRankTolerance).dimension(), 3);
  EXPECT_EQ(ComputeAffineHull(VPolytope(1e4 * V), kRelativeRankTolerance).dimension(), 3);
}

TEST(AffineHullTest, APointHasDimensionZeroAndEmptyIsAnError) {
  EXPECT_EQ(ComputeAffineHull(VPolytope(Eigen::Vector2d(1, 1)), kRelativeRankTolerance).dimension(), 0);
  EXPECT_THROW(ComputeAffineHull(VPolytope::MakeEmpty(2), kRelativeRankTolerance), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
