#include "actpoly/geometry/interior.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace actpoly {
namespace {

HPolytope Box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, 0, 1, -1, 0, 0, -1;
  Eigen::VectorXd b(4);
  b << upper, -lower;
  return HPolytope(A, b);
}

TEST(InteriorTest, TheInscribedBallOfARectangleTouchesItsLongSides) {
  const InscribedBall ball = LargestInscribedBall(Box({0, 0}, {4, 2}));
  ASSERT_EQ(ball.status, LpStatus::kOptimal);
  EXPECT_NEAR(ball.radius, 1.0, 1e-9);
  EXPECT_NEAR(ball.centre.y(), 1.0, 1e-9);
  EXPECT_GE(ball.centre.x(), 1.0 - 1e-9);  // any centre along the middle line
  EXPECT_LE(ball.centre.x(), 3.0 + 1e-9);
}

TEST(InteriorTest, AnInfeasibleSystemHasANegativeRadius) {
  // x ≤ 0 and x ≥ 2: every point misses one of them by at least 1.
  Eigen::MatrixXd A(2, 1);
  A << 1, -1;
  const InscribedBall ball = LargestInscribedBall(HPolytope(A, Eigen::Vector2d(0, -2)));
  ASSERT_EQ(ball.status, LpStatus::kOptimal);
  EXPECT_NEAR(ball.radius, -1.0, 1e-9);
}

TEST(InteriorTest, AnUnboundedSetHasTheCappedRadius) {
  // The half-plane y ≤ 5: radius capped at max(1, DataScale(b)) = 5.
  const InscribedBall ball = LargestInscribedBall(HPolytope(Eigen::RowVector2d(0, 1), Eigen::VectorXd::Constant(1, 5)));
  ASSERT_EQ(ball.status, LpStatus::kOptimal);
  EXPECT_NEAR(ball.radius, 5.0, 1e-9);
}

TEST(InteriorTest, ImplicitEqualitiesAreTheRowsTightOnTheWholeSet) {
  // The segment y = 1, 0 ≤ x ≤ 3, written as four inequalities.
  HPolytope P = Box({0, 1}, {3, 1});
  EXPECT_NEAR(LargestInscribedBall(P).radius, 0.0, 1e-9);
  EXPECT_EQ(ImplicitEqualities(P, 1e-9), (std::vector<int>{1, 3}));
  EXPECT_TRUE(ImplicitEqualities(Box({0, 0}, {1, 1}), 1e-9).empty());
  EXPECT_THROW((void)ImplicitEqualities(P, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
