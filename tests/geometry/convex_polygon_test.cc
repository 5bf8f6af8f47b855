#include "actpoly/geometry/convex_polygon.h"

#include <gtest/gtest.h>

namespace actpoly {
namespace {

TEST(ConvexPolygonTest, OrdersVerticesCounterClockwiseAndGivesTheArea) {
  Eigen::Matrix2Xd points(2, 4);
  points << 1, 0, 1, 0,  //
      1, 0, 0, 1;        // a unit square, shuffled
  const ConvexPolygon square = OrderConvexPolygon(points, 1e-9);
  ASSERT_EQ(square.vertices.cols(), 4);
  EXPECT_NEAR(square.area, 1.0, 1e-12);
  for (Eigen::Index i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = square.vertices.col(i), b = square.vertices.col((i + 1) % 4),
                          c = square.vertices.col((i + 2) % 4);
    const Eigen::Vector2d u = b - a, v = c - b;
    EXPECT_GT(u.x() * v.y() - u.y() * v.x(), 0.0);  // turns left at every corner
  }
}

TEST(ConvexPolygonTest, DropsRepeatedAndCollinearPoints) {
  Eigen::Matrix2Xd points(2, 6);
  points << 0, 2, 2, 0, 1, 2 + 1e-12,  //
      0, 0, 2, 2, 0, 2;                  // a square, a mid-edge point, a repeat
  const ConvexPolygon square = OrderConvexPolygon(points, 1e-9);
  EXPECT_EQ(square.vertices.cols(), 4);
  EXPECT_NEAR(square.area, 4.0, 1e-9);
}

TEST(ConvexPolygonTest, ASegmentOrAPointHasNoArea) {
  Eigen::Matrix2Xd segment(2, 3);
  segment << 0, 1, 2, 0, 1, 2;
  const ConvexPolygon flat = OrderConvexPolygon(segment, 1e-9);
  EXPECT_EQ(flat.vertices.cols(), 2);
  EXPECT_EQ(flat.area, 0.0);
  EXPECT_EQ(OrderConvexPolygon(Eigen::Matrix2Xd::Zero(2, 3), 1e-9).vertices.cols(), 1);
}

}  // namespace
}  // namespace actpoly
