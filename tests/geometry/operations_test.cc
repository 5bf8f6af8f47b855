#include "actpoly/geometry/operations.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace actpoly {
namespace {

TEST(OperationsTest, AffineImageMapsPointsAndRays) {
  Eigen::MatrixXd V(2, 2);
  V << 0, 1, 0, 0;
  const VPolytope P(V, Eigen::Vector2d::UnitY());
  Eigen::Matrix2d M;
  M << 2, 0, 0, 0;  // the ray is mapped to zero and dropped
  const VPolytope image = AffineImage(P, M, Eigen::Vector2d(1, 1));
  EXPECT_EQ(image.num_rays(), 0);
  EXPECT_TRUE(image.vertices().col(1).isApprox(Eigen::Vector2d(3, 1)));
}

TEST(OperationsTest, AffinePreimageOfABox) {
  const HPolytope box = HPolytope::MakeBox(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  // { x : 2x + t ∈ box } = [−1, 0] × [−0.5, 0.5] for t = (1, 0).
  const HPolytope pre = AffinePreimage(box, 2 * Eigen::Matrix2d::Identity(), Eigen::Vector2d(1, 0));
  EXPECT_TRUE(pre.Contains(Eigen::Vector2d(-1, 0.5), 1e-12));
  EXPECT_FALSE(pre.Contains(Eigen::Vector2d(0.1, 0), 1e-12));
}

TEST(OperationsTest, AffinePreimageDropsVoidRowsAndDetectsEmptiness) {
  const HPolytope box = HPolytope::MakeBox(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  const Eigen::MatrixXd onto_x = Eigen::Vector2d::UnitX();  // R → R², y ≡ t_y
  const HPolytope line = AffinePreimage(box, onto_x, Eigen::Vector2d(0, 0.5));
  EXPECT_EQ(line.ambient_dimension(), 1);
  EXPECT_EQ(line.num_inequalities(), 2);
  EXPECT_TRUE(AffinePreimage(box, onto_x, Eigen::Vector2d(0, 2)).IsEmpty());
}

TEST(OperationsTest, IntersectionAndProducts) {
  const HPolytope a = HPolytope::MakeBox(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2));
  const HPolytope b = HPolytope::MakeBox(Eigen::Vector2d(1, 1), Eigen::Vector2d(3, 3));
  const HPolytope both = Intersection(a, b);
  EXPECT_TRUE(both.Contains(Eigen::Vector2d(1.5, 1.5), 0));
  EXPECT_FALSE(both.Contains(Eigen::Vector2d(0.5, 1.5), 0));
  EXPECT_THROW(Intersection(a, HPolytope::MakeEmpty(3)), std::invalid_argument);

  const HPolytope product = CartesianProduct(a, b);
  EXPECT_EQ(product.ambient_dimension(), 4);
  EXPECT_TRUE(product.Contains(Eigen::Vector4d(0, 2, 3, 1), 0));

  Eigen::MatrixXd V(1, 2);
  V << 0, 1;
  const VPolytope square = CartesianProduct(VPolytope(V), VPolytope(V));
  EXPECT_EQ(square.num_vertices(), 4);
  EXPECT_TRUE(square.Contains(Eigen::Vector2d(0.5, 0.5), 1e-12));
}

}  // namespace
}  // namespace actpoly
