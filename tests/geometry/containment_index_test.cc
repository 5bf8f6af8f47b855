#include "actpoly/geometry/containment_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace actpoly {
namespace {

// Random polytopes {a_jᵀx ≤ b_j} around the origin in R^d, and points near
// and far, some within 1e-9 of a facet: the index answers as Contains does,
// for a reference point inside, outside and far away, with few or many
// clusters.
TEST(ContainmentIndexTest, AnswersAsContainsForAnyReferencePoint) {
  std::mt19937_64 rng(20261215);
  std::normal_distribution<double> normal;
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int d = 2 + trial % 6, m = 20 + 37 * (trial % 7);
    Eigen::MatrixXd A(m, d);
    for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = normal(rng);
    Eigen::VectorXd b = Eigen::VectorXd::Constant(m, 1.0) + 0.3 * Eigen::VectorXd::Random(m).cwiseAbs();
    const HPolytope P(A, b);
    const Eigen::VectorXd references[] = {Eigen::VectorXd::Zero(d), Eigen::VectorXd::Constant(d, 3.0),
                                          Eigen::VectorXd::Constant(d, -40.0)};
    for (const Eigen::VectorXd& c : references) {
      for (const int clusters : {0, 1, 5, m}) {
        const ContainmentIndex index(P, c, clusters);
        for (int q = 0; q < 200; ++q) {
          Eigen::VectorXd x(d);
          for (int i = 0; i < d; ++i) x[i] = (q % 2 ? 0.4 : 1.5) * normal(rng);
          if (q % 5 == 0) {
            // Onto the boundary along a ray from the origin, then 1e-9 in or out.
            const Eigen::VectorXd rate = P.A() * x;
            double s = INFINITY;
            for (int j = 0; j < m; ++j) {
              if (rate[j] > 0) s = std::min(s, P.b()[j] / rate[j]);
            }
            // Near the boundary at every scale the float bounds round at.
            const double offset = std::pow(10.0, -3.0 - 2.0 * (q / 5 % 4));
            x *= s * (1.0 + (q % 10 == 0 ? offset : -offset));
          }
          const bool expected = P.Contains(x, 1e-10);
          ASSERT_EQ(index.Contains(x, 1e-10), expected) << "trial " << trial << " q " << q;
          (expected ? inside : outside)++;
        }
      }
    }
  }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 5000);
}

// Points far beyond the float range of the bounds: the same answers as
// Contains.
TEST(ContainmentIndexTest, FarPointsAgree) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(40, 4);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = normal(rng);
  const HPolytope P(A, Eigen::VectorXd::Ones(40));
  const ContainmentIndex index(P, Eigen::VectorXd::Zero(4));
  int inside = 0;
  for (const double scale : {0.1, 1.0, 1e20, 1e35, 1e40}) {
    for (int q = 0; q < 50; ++q) {
      Eigen::VectorXd x(4);
      for (int i = 0; i < 4; ++i) x[i] = scale * normal(rng);
      ASSERT_EQ(index.Contains(x, 1e-9), P.Contains(x, 1e-9)) << "scale " << scale << " q " << q;
      inside += P.Contains(x, 1e-9);
    }
  }
  EXPECT_GT(inside, 10);
}

TEST(ContainmentIndexTest, BatchEqualitiesAndEmptyRowsAgree) {
  // A square in the plane z = 1 of R³: the equality decides as well.
  Eigen::MatrixXd A(4, 3);
  A << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0;
  const HPolytope square(A, Eigen::Vector4d::Ones(), Eigen::RowVector3d(0, 0, 1), Eigen::VectorXd::Ones(1));
  const ContainmentIndex index(square, Eigen::Vector3d(0, 0, 1));
  Eigen::MatrixXd X(3, 4);
  X << 0.5, 0.5, 1.5, 1.0, 0.5, 0.5, 0.0, -1.0, 1.0, 1.1, 1.0, 1.0;
  const std::vector<bool> expected = {true, false, false, true};
  EXPECT_EQ(index.ContainsBatch(X, 1e-9), expected);
  // No inequalities at all: the equalities alone.
  const HPolytope plane(Eigen::MatrixXd(0, 3), Eigen::VectorXd(0), Eigen::RowVector3d(0, 0, 1), Eigen::VectorXd::Ones(1));
  EXPECT_TRUE(ContainmentIndex(plane, Eigen::Vector3d::Zero()).Contains(Eigen::Vector3d(5, -3, 1), 1e-9));
  EXPECT_THROW((void)index.Contains(Eigen::Vector2d(0, 0), 1e-9), std::invalid_argument);
  EXPECT_THROW(ContainmentIndex(square, Eigen::Vector3d(0, 0, NAN)), std::invalid_argument);
  EXPECT_THROW(ContainmentIndex(square, Eigen::Vector3d::Zero(), -1), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
