#include "actpoly/geometry/v_polytope.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace actpoly {
namespace {

Eigen::MatrixXd Triangle() {
  Eigen::MatrixXd V(2, 3);
  V << 0, 1, 0, 0, 0, 1;
  return V;
}

TEST(VPolytopeTest, ContainsPointsOfTheHullOnly) {
  const VPolytope T(Triangle());
  EXPECT_TRUE(T.Contains(Eigen::Vector2d(0.25, 0.25), 1e-12));
  EXPECT_TRUE(T.Contains(Eigen::Vector2d(0.5, 0.5), 1e-12));
  EXPECT_FALSE(T.Contains(Eigen::Vector2d(0.6, 0.6), 1e-6));
  EXPECT_TRUE(T.Contains(Eigen::Vector2d(0.5005, 0.5), 1e-3));
}

TEST(VPolytopeTest, RaysExtendTheHull) {
  const VPolytope P(Triangle(), Eigen::Vector2d(3, 0));
  EXPECT_NEAR(P.rays().col(0).norm(), 1.0, 1e-15);
  EXPECT_TRUE(P.Contains(Eigen::Vector2d(100, 0.5), 1e-9));
  EXPECT_FALSE(P.Contains(Eigen::Vector2d(100, 1.5), 1e-9));
  EXPECT_FALSE(P.IsBounded());
  EXPECT_EQ(P.Support(Eigen::Vector2d(1, 0)).status, SupportStatus::kUnbounded);
  const SupportResult up = P.Support(Eigen::Vector2d(0, 1));
  ASSERT_EQ(up.status, SupportStatus::kFinite);
  EXPECT_DOUBLE_EQ(up.value, 1.0);
}

TEST(VPolytopeTest, EmptyHasNoPoints) {
  const VPolytope E = VPolytope::MakeEmpty(3);
  EXPECT_TRUE(E.IsEmpty());
  EXPECT_TRUE(E.IsBounded());
  EXPECT_FALSE(E.Contains(Eigen::Vector3d::Zero(), 1.0));
  EXPECT_EQ(E.Support(Eigen::Vector3d::UnitX()).status, SupportStatus::kEmpty);
}

TEST(VPolytopeTest, RejectsBadInput) {
  EXPECT_THROW(VPolytope(Eigen::MatrixXd(0, 3)), std::invalid_argument);
  Eigen::MatrixXd V = Triangle();
  V(0, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(VPolytope{V}, std::invalid_argument);
  EXPECT_THROW(VPolytope(Triangle(), Eigen::Vector2d::Zero()), std::invalid_argument);
  EXPECT_THROW(VPolytope(Triangle(), Eigen::Vector3d::UnitX()), std::invalid_argument);
  EXPECT_THROW(VPolytope(Eigen::MatrixXd(2, 0), Eigen::Vector2d::UnitX()), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
