// A summand's exact faces from its inequalities: a cube (8 vertices, 12
// edges, 6 squares), a square pyramid whose apex row meets four others at
// one point, and sets that are not bounded polytopes of dimension three.

#include "minkowski/exact_summand.h"

#include <gtest/gtest.h>

#include <bit>

namespace actpoly::internal::minkowski {
namespace {

int Count(const ExactSummand& s, int dim) {
  int count = 0;
  for (const ExactFace& f : s.faces) count += f.dim == dim;
  return count;
}

TEST(ExactSummandTest, CubeHasItsFaces) {
  Eigen::MatrixXd A(6, 3);
  A << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  const Eigen::VectorXd b = Eigen::VectorXd::Constant(6, 0.1);  // not a binary fraction
  const ExactSummand s = ExactSummandFaces(A, b);
  ASSERT_TRUE(s.full);
  EXPECT_EQ(s.points.cols(), 8);
  EXPECT_EQ(Count(s, 1), 12);
  EXPECT_EQ(Count(s, 2), 6);
  EXPECT_EQ(Count(s, 3), 1);
  for (const ExactFace& f : s.faces) {
    EXPECT_EQ(std::popcount(f.points), f.dim == 3 ? 8 : 2 * f.dim);
    EXPECT_EQ(s.FaceDimension(f.points), f.dim);
  }
  for (Eigen::Index v = 0; v < 8; ++v) EXPECT_DOUBLE_EQ(s.points.col(v).cwiseAbs().maxCoeff(), 0.1);
}

TEST(ExactSummandTest, PyramidApexIsOneVertexOnFourRows) {
  // Base z ≥ 0 and four sides 3|x| + z ≤ 0.3, 3|y| + z ≤ 0.3 through the
  // apex (0, 0, 0.3).
  Eigen::MatrixXd A(5, 3);
  A << 0, 0, -1, 3, 0, 1, -3, 0, 1, 0, 3, 1, 0, -3, 1;
  Eigen::VectorXd b(5);
  b << 0, 0.3, 0.3, 0.3, 0.3;
  const ExactSummand s = ExactSummandFaces(A, b);
  ASSERT_TRUE(s.full);
  EXPECT_EQ(s.points.cols(), 5);
  EXPECT_EQ(Count(s, 1), 8);
  EXPECT_EQ(Count(s, 2), 5);
}

TEST(ExactSummandTest, FlatOrUnboundedSetsAreNotFull) {
  Eigen::MatrixXd A(3, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_FALSE(ExactSummandFaces(A, Eigen::VectorXd::Ones(3)).full);  // an orthant: one vertex
  Eigen::MatrixXd B(5, 3);
  B << 0, 0, 1, 0, 0, -1, -1, 0, 0, 0, -1, 0, 1, 1, 0;
  Eigen::VectorXd d(5);
  d << 0, 0, 0, 0, 1;
  EXPECT_FALSE(ExactSummandFaces(B, d).full);  // a triangle in z = 0
}

}  // namespace
}  // namespace actpoly::internal::minkowski
