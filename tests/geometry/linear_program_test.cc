#include "actpoly/geometry/linear_program.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "actpoly/geometry/tolerances.h"
#include "cases.h"

namespace actpoly {
namespace {

const Eigen::MatrixXd kNoC(0, 2);
const Eigen::VectorXd kNoD(0);

TEST(LinearProgramTest, SolvesATextbookProblem) {
  // max 3x + 2y  s.t. x + y ≤ 4, x + 3y ≤ 6, x ≤ 3, x, y ≥ 0  →  (3, 1), 11.
  Eigen::MatrixXd A(5, 2);
  A << 1, 1, 1, 3, 1, 0, -1, 0, 0, -1;
  Eigen::VectorXd b(5);
  b << 4, 6, 3, 0, 0;
  const LinearProgramResult lp = SolveLinearProgram(Eigen::Vector2d(3, 2), A, b, kNoC, kNoD, kRelativeLpTolerance);
  ASSERT_EQ(lp.status, LpStatus::kOptimal);
  EXPECT_NEAR(lp.value, 11.0, 1e-9);
  EXPECT_TRUE(lp.x.isApprox(Eigen::Vector2d(3, 1), 1e-9));
}

TEST(LinearProgramTest, HandlesFreeVariablesNegativeRightHandSidesAndEqualities) {
  // max −x  s.t. x ≥ 2 (−x ≤ −2), y free, x + y = 5  →  x = 2, y = 3.
  Eigen::MatrixXd A(1, 2);
  A << -1, 0;
  const LinearProgramResult lp =
      SolveLinearProgram(Eigen::Vector2d(-1, 0), A, Eigen::VectorXd::Constant(1, -2), Eigen::RowVector2d(1, 1),
                         Eigen::VectorXd::Constant(1, 5), kRelativeLpTolerance);
  ASSERT_EQ(lp.status, LpStatus::kOptimal);
  EXPECT_TRUE(lp.x.isApprox(Eigen::Vector2d(2, 3), 1e-9));
}

TEST(LinearProgramTest, ReportsInfeasibleAndUnbounded) {
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, -1, 0;
  EXPECT_EQ(SolveLinearProgram(Eigen::Vector2d(1, 0), A, Eigen::Vector2d(0, -1), kNoC, kNoD, 1e-9).status,
            LpStatus::kInfeasible);
  EXPECT_EQ(SolveLinearProgram(Eigen::Vector2d(0, 1), A, Eigen::Vector2d(1, 1), kNoC, kNoD, 1e-9).status,
            LpStatus::kUnbounded);
}

TEST(LinearProgramTest, DegenerateVertexDoesNotCycle) {
  // Many constraints through the optimum (0, 0, 1) of max z over a pyramid.
  const int faces = 12;
  Eigen::MatrixXd A(faces + 1, 3);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(faces + 1);
  for (int j = 0; j < faces; ++j) {
    const double t = 2 * 3.14159265358979 * j / faces;
    A.row(j) << std::cos(t), std::sin(t), 1.0;  // cos t x + sin t y + z ≤ 1
    b(j) = 1.0;
  }
  A.row(faces) << 0, 0, -1;
  const LinearProgramResult lp =
      SolveLinearProgram(Eigen::Vector3d(0, 0, 1), A, b, Eigen::MatrixXd(0, 3), kNoD, kRelativeLpTolerance);
  ASSERT_EQ(lp.status, LpStatus::kOptimal);
  EXPECT_NEAR(lp.value, 1.0, 1e-9);
}

TEST(LinearProgramTest, MatchesTheBestVertexOnRandomBoxes) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d c(uniform(rng), uniform(rng), uniform(rng));
    const Eigen::Vector3d lo(uniform(rng) - 2, uniform(rng) - 2, uniform(rng) - 2);
    const Eigen::Vector3d hi(uniform(rng) + 2, uniform(rng) + 2, uniform(rng) + 2);
    Eigen::MatrixXd A(6, 3);
    A << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
    Eigen::VectorXd b(6);
    b << hi, -lo;
    const LinearProgramResult lp = SolveLinearProgram(c, A, b, Eigen::MatrixXd(0, 3), kNoD, kRelativeLpTolerance);
    ASSERT_EQ(lp.status, LpStatus::kOptimal);
    double best = 0.0;
    for (int i = 0; i < 3; ++i) best += c(i) > 0 ? c(i) * hi(i) : c(i) * lo(i);
    EXPECT_NEAR(lp.value, best, 1e-9);
  }
}

TEST(LinearProgramTest, RejectsBadSizesAndNonFiniteEntries) {
  EXPECT_THROW((void)SolveLinearProgram(Eigen::Vector2d(1, 0), Eigen::MatrixXd::Identity(3, 3), Eigen::Vector3d::Ones(),
                                        kNoC, kNoD, 1e-9),
               std::invalid_argument);
  EXPECT_THROW((void)SolveLinearProgram(Eigen::Vector2d(std::nan(""), 0), Eigen::MatrixXd::Identity(2, 2),
                                        Eigen::Vector2d::Ones(), kNoC, kNoD, 1e-9),
               std::invalid_argument);
}

}  // namespace
}  // namespace actpoly

namespace actpoly {
namespace {

// Regression: with Bland's rule alone the ratio test took pivots of 1e-11
// and returned "optimal" points 5e-3 outside a 63-facet 6-D hull. Every
// vertex of the 6-D cross-polytope lies on 32 of its 64 facets.
TEST(LinearProgramTest, DegenerateCrossPolytopeSupportIsExactRegression) {
  const int d = 6;
  const Eigen::MatrixXd A = testing::CrossPolytopeRows(d);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(1 << d);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd u(d);
    for (int i = 0; i < d; ++i) u(i) = normal(rng);
    const LinearProgramResult lp = SolveLinearProgram(u, A, b, Eigen::MatrixXd(0, d), Eigen::VectorXd(0), 1e-9);
    ASSERT_EQ(lp.status, LpStatus::kOptimal);
    EXPECT_NEAR(lp.value, u.cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((A * lp.x - b).maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace actpoly
