#include "actpoly/geometry/internal/span_counter.h"

#include <gtest/gtest.h>

#include <Eigen/Core>

namespace actpoly::internal {
namespace {

TEST(SpanCounterTest, CountsTheRankOfVectorsAddedOneAtATime) {
  SpanCounter span(3, 1e-9);
  EXPECT_TRUE(span.Add(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(span.Add(Eigen::Vector3d(1, 1, 0)));
  EXPECT_FALSE(span.Add(Eigen::Vector3d(2, -3, 0)));     // in the span
  EXPECT_FALSE(span.Add(Eigen::Vector3d(1, 1, 1e-12)));  // within the tolerance
  EXPECT_EQ(span.rank(), 2);
  EXPECT_TRUE(span.Add(Eigen::Vector3d(0, 0, 1)));
  EXPECT_FALSE(span.Add(Eigen::Vector3d(5, 6, 7)));  // full: nothing adds
  EXPECT_EQ(span.rank(), 3);
}

TEST(SpanCounterTest, TheBasisIsOrthonormalAndCompletesToTheSpace) {
  for (const int d : {3, 6, 11}) {  // fixed-size loops, the generic loop and the heap
    SpanCounter span(d, 1e-9);
    Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(d, 1.0, 2.0);
    ASSERT_TRUE(span.Add(v));
    v[0] += 1e-3;  // nearly parallel: orthogonalised twice
    ASSERT_TRUE(span.Add(v));
    span.CompleteBasis();
    ASSERT_EQ(span.rank(), d);
    Eigen::MatrixXd E(d, d);
    for (int q = 0; q < d; ++q) E.col(q) = Eigen::Map<const Eigen::VectorXd>(span.basis_vector(q), d);
    EXPECT_TRUE((E.transpose() * E).isIdentity(1e-12)) << d;
    span.Truncate(1);
    EXPECT_EQ(span.rank(), 1);
    EXPECT_FALSE(span.Add(Eigen::VectorXd::LinSpaced(d, 2.0, 4.0)));  // the first vector's direction
  }
}

}  // namespace
}  // namespace actpoly::internal
