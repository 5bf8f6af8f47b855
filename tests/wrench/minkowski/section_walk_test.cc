#include "minkowski/section_walk.h"

#include <gtest/gtest.h>

#include "summands.h"

namespace actpoly::internal::minkowski {
namespace {

// The cube [−1, 1]⁶ as the sum of six segments, cut by the plane of x₁, x₂
// through the point (0, 0, ½, 0, 0, 0): the square [−1, 1]², its edges on
// the facets x₁ = ±1, x₂ = ±1.
TEST(SectionWalkTest, APlaneThroughACubeCutsASquare) {
  WalkWorkspace workspace;
  FacetWalk walk(workspace, testing::CubeSegments());
  ASSERT_EQ(walk.dimension(), 6);
  ASSERT_TRUE(walk.basis().isIdentity(1e-12) || (walk.basis().transpose() * walk.basis()).isIdentity(1e-12));
  const Eigen::Matrix<double, 6, 6> B = walk.basis();
  Eigen::Matrix<double, 6, 2> D = Eigen::Matrix<double, 6, 2>::Zero();
  D(0, 0) = D(1, 1) = 1.0;
  const Vec6 p0 = Vec6::Unit(2) * 0.5;
  SectionWalk section(walk, B.transpose() * (p0 - walk.offset()), B.transpose() * D);
  std::vector<int> facets;
  std::vector<Eigen::Vector2d> corners;
  ASSERT_TRUE(section.Walk(B.transpose() * Vec6(1, 0.1, 0, 0, 0, 0), facets, corners)) << section.message();
  ASSERT_EQ(facets.size(), 4u);
  for (size_t e = 0; e < 4; ++e) {
    const Eigen::VectorXd a = walk.AmbientNormal(facets[e]);
    EXPECT_NEAR(a.head<2>().cwiseAbs().sum(), 1.0, 1e-12);  // ±e₁ or ±e₂
    EXPECT_NEAR(corners[e].cwiseAbs().maxCoeff(), 1.0, 1e-9);
    EXPECT_NEAR(corners[e].cwiseAbs().minCoeff(), 1.0, 1e-9);  // a corner of the square
    // Counter-clockwise: each corner a quarter turn after the last.
    const Eigen::Vector2d last = corners[(e + 3) % 4];
    EXPECT_GT(last.x() * corners[e].y() - last.y() * corners[e].x(), 0.0);
  }
}

TEST(SectionWalkTest, APlaneThatMissesTheSumIsNoPolygon) {
  WalkWorkspace workspace;
  FacetWalk walk(workspace, testing::CubeSegments());
  const Eigen::Matrix<double, 6, 6> B = walk.basis();
  Eigen::Matrix<double, 6, 2> D = Eigen::Matrix<double, 6, 2>::Zero();
  D(0, 0) = D(1, 1) = 1.0;
  SectionWalk section(walk, B.transpose() * (Vec6::Unit(2) * 3.0 - walk.offset()), B.transpose() * D);
  std::vector<int> facets;
  std::vector<Eigen::Vector2d> corners;
  EXPECT_FALSE(section.Walk(B.transpose() * Vec6::Unit(2), facets, corners));
  EXPECT_FALSE(section.message().empty());
}

}  // namespace
}  // namespace actpoly::internal::minkowski
