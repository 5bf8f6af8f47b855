#include "actpoly/geometry/dual_simplex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>

#include "actpoly/geometry/linear_program.h"
#include "actpoly/geometry/tolerances.h"
#include "cases.h"

namespace actpoly {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(DualSimplexTest, SolvesATextbookProblemWithBounds) {
  // max 3x + 2y  s.t. x + y ≤ 4, x + 3y ≤ 6, 0 ≤ x ≤ 3, 0 ≤ y ≤ 10  →  (3, 1), 11.
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, 1, 3;
  DualSimplex lp(A, Eigen::MatrixXd(0, 2), Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 10));
  const LinearProgramResult result =
      lp.Maximise(Eigen::Vector2d(3, 2), Eigen::Vector2d(4, 6), Eigen::VectorXd(0), kRelativeLpTolerance);
  ASSERT_EQ(result.status, LpStatus::kOptimal);
  EXPECT_NEAR(result.value, 11.0, 1e-9);
  EXPECT_TRUE(result.x.isApprox(Eigen::Vector2d(3, 1), 1e-9));
  EXPECT_FALSE(lp.warm_started());
}

TEST(DualSimplexTest, SatisfiesEqualitiesFromEitherSide) {
  // max −x  s.t. x + y = d, −5 ≤ x, y ≤ 5: x = d − 5 for d ∈ [0, 10].
  DualSimplex lp(Eigen::MatrixXd(0, 2), Eigen::RowVector2d(1, 1), Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  for (const double d : {7.0, 2.0, -1.0, 9.5}) {
    const LinearProgramResult result =
        lp.Maximise(Eigen::Vector2d(-1, 0), Eigen::VectorXd(0), Eigen::VectorXd::Constant(1, d), 1e-9);
    ASSERT_EQ(result.status, LpStatus::kOptimal) << d;
    EXPECT_NEAR(result.x[0], std::max(d - 5.0, -5.0), 1e-9) << d;
    EXPECT_NEAR(result.x.sum(), d, 1e-9) << d;
  }
  // d = 11 cannot be reached inside the box.
  EXPECT_EQ(lp.Maximise(Eigen::Vector2d(-1, 0), Eigen::VectorXd(0), Eigen::VectorXd::Constant(1, 11.0), 1e-9).status,
            LpStatus::kInfeasible);
}

TEST(DualSimplexTest, DependentEqualitiesAreKeptOrRefused) {
  // x + y = d twice and 2x + 2y = 2d: one independent equality.
  Eigen::MatrixXd C(3, 2);
  C << 1, 1, 1, 1, 2, 2;
  DualSimplex lp(Eigen::MatrixXd(0, 2), C, Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  const LinearProgramResult result =
      lp.Maximise(Eigen::Vector2d(1, 0), Eigen::VectorXd(0), Eigen::Vector3d(3, 3, 6), 1e-9);
  ASSERT_EQ(result.status, LpStatus::kOptimal);
  EXPECT_TRUE(result.x.isApprox(Eigen::Vector2d(5, -2), 1e-9));
  // Inconsistent copies: no point satisfies both.
  EXPECT_EQ(lp.Maximise(Eigen::Vector2d(1, 0), Eigen::VectorXd(0), Eigen::Vector3d(3, 3, 7), 1e-9).status,
            LpStatus::kInfeasible);
}

TEST(DualSimplexTest, ReportsInfeasibleRows) {
  Eigen::MatrixXd A(2, 1);
  A << 1, -1;  // x ≤ 0 and x ≥ 1
  DualSimplex lp(A, Eigen::MatrixXd(0, 1), Eigen::VectorXd::Constant(1, -10), Eigen::VectorXd::Constant(1, 10));
  EXPECT_EQ(lp.Maximise(Eigen::VectorXd::Ones(1), Eigen::Vector2d(0, -1), Eigen::VectorXd(0), 1e-9).status,
            LpStatus::kInfeasible);
  // The same matrices with a consistent b: the warm start must not carry the
  // infeasibility over.
  const LinearProgramResult result =
      lp.Maximise(Eigen::VectorXd::Ones(1), Eigen::Vector2d(2, -1), Eigen::VectorXd(0), 1e-9);
  ASSERT_EQ(result.status, LpStatus::kOptimal);
  EXPECT_NEAR(result.value, 2.0, 1e-9);
}

TEST(DualSimplexTest, DegenerateCrossPolytopeDoesNotCycle) {
  // Every vertex of the 6-D cross-polytope lies on 32 of its 64 facets; the
  // first basis (the box corner) is dual degenerate in every coordinate.
  const int d = 6;
  const Eigen::MatrixXd A = testing::CrossPolytopeRows(d);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(1 << d);
  DualSimplex lp(A, Eigen::MatrixXd(0, d), Eigen::VectorXd::Constant(d, -2), Eigen::VectorXd::Constant(d, 2));
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd u(d);
    for (int i = 0; i < d; ++i) u(i) = normal(rng);
    if (trial % 3 == 0) u.tail(3).setZero();  // ties in the objective too
    const LinearProgramResult result = lp.Maximise(u, b, Eigen::VectorXd(0), 1e-9);
    ASSERT_EQ(result.status, LpStatus::kOptimal) << trial;
    EXPECT_NEAR(result.value, u.cwiseAbs().maxCoeff(), 1e-9) << trial;
    EXPECT_LE((A * result.x - b).maxCoeff(), 1e-9) << trial;
  }
}

// Random bounded LPs: the optimum value equals the general two-phase
// simplex's, for a fresh objective each time (warm or cold) and for a
// stream of right-hand sides with the objective fixed (always warm).
TEST(DualSimplexTest, AgreesWithTheGeneralSimplexOnRandomProblems) {
  std::mt19937_64 rng(20261215);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  int warm = 0, solves = 0, optimal = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 12, m = 3 * n, p = trial % 3 == 0 ? 0 : std::min(n - 1, 1 + trial % 4);
    Eigen::MatrixXd A(m, n), C(p, n);
    for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = normal(rng);
    for (Eigen::Index i = 0; i < C.size(); ++i) C(i) = normal(rng);
    Eigen::VectorXd lower(n), upper(n);
    for (int j = 0; j < n; ++j) {
      lower[j] = -uniform(rng);
      upper[j] = uniform(rng);
    }
    DualSimplex lp(A, C, lower, upper);
    Eigen::MatrixXd A_all(m + 2 * n, n);
    A_all << A, Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd c(n);
    for (int solve = 0; solve < 12; ++solve) {
      if (solve % 4 == 0) {
        for (int j = 0; j < n; ++j) c[j] = normal(rng);
      }
      Eigen::VectorXd b(m), d(p);
      for (int i = 0; i < m; ++i) b[i] = uniform(rng) - 0.4;
      // d from a point of the box, so most instances are feasible.
      Eigen::VectorXd inside(n);
      for (int j = 0; j < n; ++j) inside[j] = 0.5 * (lower[j] + upper[j]) + 0.2 * normal(rng);
      d = C * inside;
      Eigen::VectorXd b_all(m + 2 * n);
      b_all << b, upper, -lower;
      const LinearProgramResult reference = SolveLinearProgram(c, A_all, b_all, C, d, kRelativeLpTolerance);
      const LinearProgramResult result = lp.Maximise(c, b, d, kRelativeLpTolerance);
      ++solves;
      warm += lp.warm_started();
      ASSERT_NE(reference.status, LpStatus::kIterationLimit);
      ASSERT_EQ(result.status, reference.status) << "trial " << trial << " solve " << solve;
      if (result.status != LpStatus::kOptimal) continue;
      ++optimal;
      EXPECT_NEAR(result.value, reference.value, 1e-7 * std::max(1.0, std::abs(reference.value)))
          << "trial " << trial << " solve " << solve;
      EXPECT_LE((A * result.x - b).maxCoeff(), 1e-8);
      if (p > 0) {
        EXPECT_LE((C * result.x - d).cwiseAbs().maxCoeff(), 1e-8);
        // The equalities' multipliers y price them exactly: dropping C x = d
        // for the objective c − Cᵀy leaves the optimum value, less yᵀd.
        Eigen::VectorXd y;
        ASSERT_TRUE(lp.EqualityMultipliers(y));
        const LinearProgramResult priced = SolveLinearProgram(
            c - C.transpose() * y, A_all, b_all, Eigen::MatrixXd(0, n), Eigen::VectorXd(0), kRelativeLpTolerance);
        ASSERT_EQ(priced.status, LpStatus::kOptimal);
        EXPECT_NEAR(priced.value + y.dot(d), result.value, 1e-7 * std::max(1.0, std::abs(reference.value)))
            << "trial " << trial << " solve " << solve;
      }
      EXPECT_LE((result.x - upper).maxCoeff(), 1e-8);
      EXPECT_LE((lower - result.x).maxCoeff(), 1e-8);
    }
  }
  // Three of every four solves keep the objective: all of those start warm.
  EXPECT_GE(warm, solves * 3 / 4);
  // Both outcomes are exercised.
  EXPECT_GT(optimal, solves / 4);
  EXPECT_LT(optimal, solves);
}

// One LP, block-sparse like the lifted containment systems (13 variables,
// rows of 4 and of 8 nonzeros), over a long stream of right-hand sides with
// the objective fixed: every solve starts from the last basis, so the
// rank-one updates, the vertex followed along the pivots and the
// refactorisations every kRefactorPeriod pivots accumulate over hundreds of
// pivots. Each optimum must still match the general simplex and satisfy
// every row.
TEST(DualSimplexTest, StaysAccurateOverALongWarmStream) {
  std::mt19937_64 rng(20261216);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.5, 2.0);
  const int legs = 4, n = 3 * legs + 1, m = 8 * legs, p = 6;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n), C = Eigen::MatrixXd::Zero(p, n);
  for (int i = 0; i < m; ++i) {
    A.block<1, 3>(i, 3 * (i / 8)) = Eigen::RowVector3d(normal(rng), normal(rng), normal(rng));
    A(i, n - 1) = 1.0;
  }
  for (int leg = 0; leg < legs; ++leg) {
    C.block<3, 3>(0, 3 * leg).setIdentity();
    const Eigen::Vector3d r(normal(rng), normal(rng), normal(rng));
    C.block<3, 3>(3, 3 * leg) << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  }
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -5.0), upper = Eigen::VectorXd::Constant(n, 5.0);
  upper[n - 1] = 1.0;
  DualSimplex lp(A, C, lower, upper);
  Eigen::MatrixXd A_all(m + 2 * n, n);
  A_all << A, Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd b_all(m + 2 * n);
  const Eigen::VectorXd c = Eigen::VectorXd::Unit(n, n - 1);
  int pivots = 0, optimal = 0;
  for (int solve = 0; solve < 300; ++solve) {
    Eigen::VectorXd b(m);
    for (int i = 0; i < m; ++i) b[i] = uniform(rng);
    Eigen::VectorXd inside(n);
    for (int j = 0; j < n; ++j) inside[j] = 0.5 * normal(rng);
    const Eigen::VectorXd d = C * inside;
    b_all << b, upper, -lower;
    const LinearProgramResult reference = SolveLinearProgram(c, A_all, b_all, C, d, kRelativeLpTolerance);
    const LinearProgramResult result = lp.Maximise(c, b, d, kRelativeLpTolerance);
    pivots += lp.iterations();
    ASSERT_EQ(result.status, reference.status) << "solve " << solve;
    if (result.status != LpStatus::kOptimal) continue;
    ++optimal;
    EXPECT_NEAR(result.value, reference.value, 1e-7) << "solve " << solve;
    EXPECT_LE((A * result.x - b).maxCoeff(), 1e-8) << "solve " << solve;
    EXPECT_LE((C * result.x - d).cwiseAbs().maxCoeff(), 1e-8) << "solve " << solve;
    EXPECT_LE((result.x - upper).maxCoeff(), 1e-8) << "solve " << solve;
    EXPECT_LE((lower - result.x).maxCoeff(), 1e-8) << "solve " << solve;
  }
  EXPECT_GT(pivots, 10 * DualSimplex::kRefactorPeriod);
  EXPECT_GT(optimal, 200);
}

// A sequence of LPs whose matrices drift (as a motion's samples do): after
// Update each solve starts from the last basis, and matches a fresh solver.
// A bounded LP whose matrices a test then drifts: A dense, or with two
// nonzeros per row as in a block-sparse lifted system; C dense; a box of
// ±2, b = 1, d = C·0.1; maximise x_objective.
struct DriftingLp {
  DriftingLp(int n, int m, int p, bool sparse, int objective, std::uint64_t seed)
      : rng(seed),
        A(Eigen::MatrixXd::Zero(m, n)),
        C(p, n),
        lower(Eigen::VectorXd::Constant(n, -2.0)),
        upper(Eigen::VectorXd::Constant(n, 2.0)),
        c(Eigen::VectorXd::Unit(n, objective)),
        b(Eigen::VectorXd::Constant(m, 1.0)) {
    for (int i = 0; i < m && sparse; ++i) {
      A(i, i % n) = normal(rng);
      A(i, (i + 1) % n) = normal(rng);
    }
    for (Eigen::Index i = 0; i < A.size() && !sparse; ++i) A(i) = normal(rng);
    for (Eigen::Index i = 0; i < C.size(); ++i) C(i) = normal(rng);
    d = C * Eigen::VectorXd::Constant(n, 0.1);
  }
  LinearProgramResult Solve(DualSimplex& lp) const { return lp.Maximise(c, b, d, kRelativeLpTolerance); }
  // The solver after Update to the current matrices answers as a fresh one.
  void ExpectUpdatedMatchesFresh(DualSimplex& drifting, int step) const {
    drifting.Update(A, C, lower, upper);
    const LinearProgramResult result = Solve(drifting);
    DualSimplex fresh_lp(A, C, lower, upper);
    const LinearProgramResult fresh = Solve(fresh_lp);
    ASSERT_EQ(result.status, fresh.status) << step;
    ASSERT_EQ(result.status, LpStatus::kOptimal) << step;
    EXPECT_NEAR(result.value, fresh.value, 1e-9) << step;
    EXPECT_LE((A * result.x - b).maxCoeff(), 1e-9) << step;
    EXPECT_LE((C * result.x - d).cwiseAbs().maxCoeff(), 1e-9) << step;
  }

  std::mt19937_64 rng;
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A, C;
  Eigen::VectorXd lower, upper, c, b, d;
};

TEST(DualSimplexTest, UpdatedMatricesKeepTheBasisAndMatchAFreshSolve) {
  DriftingLp lp(7, 21, 2, false, 0, 20261218);
  DualSimplex drifting(lp.A, lp.C, lp.lower, lp.upper);
  ASSERT_EQ(lp.Solve(drifting).status, LpStatus::kOptimal);
  const int cold_iterations = drifting.iterations();
  int warm = 0, warm_iterations = 0;
  for (int step = 0; step < 20; ++step) {
    for (Eigen::Index i = 0; i < lp.A.size(); ++i) lp.A(i) += 1e-3 * lp.normal(lp.rng);
    lp.ExpectUpdatedMatchesFresh(drifting, step);
    warm += drifting.warm_started();
    warm_iterations += drifting.iterations();
  }
  EXPECT_GE(warm, 18);                                   // the drift seldom breaks dual feasibility
  EXPECT_LT(warm_iterations, 20 * cold_iterations / 2);  // and the warm solves pivot far less
  // Other sizes, or bad entries, are refused.
  EXPECT_THROW(drifting.Update(lp.A.topRows(20), lp.C, lp.lower, lp.upper), std::invalid_argument);
  EXPECT_THROW(drifting.Update(lp.A, lp.C, lp.upper, lp.lower), std::invalid_argument);
  Eigen::MatrixXd bad = lp.A;
  bad(0, 0) = kInf;
  EXPECT_THROW(drifting.Update(bad, lp.C, lp.lower, lp.upper), std::invalid_argument);
  bad = lp.C;
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(drifting.Update(lp.A, bad, lp.lower, lp.upper), std::invalid_argument);
}

// Update with a few rows changed, as a motion's next sample changes them:
// the changed basic rows are swapped into the basis (or it is refactorised),
// a row that gains nonzeros rebuilds the sparse rows, and a copy made before
// keeps answering for its own matrices.
TEST(DualSimplexTest, UpdatingSomeRowsMatchesAFreshSolveAndLeavesCopiesAlone) {
  DriftingLp lp(6, 24, 2, true, 1, 20261219);
  DualSimplex drifting(lp.A, lp.C, lp.lower, lp.upper);
  ASSERT_EQ(lp.Solve(drifting).status, LpStatus::kOptimal);
  const Eigen::MatrixXd A_0 = lp.A;
  DualSimplex copy = drifting;
  DualSimplex fresh_0(A_0, lp.C, lp.lower, lp.upper);
  const double copy_value = lp.Solve(fresh_0).value;
  std::uniform_int_distribution<int> row(0, 23);
  for (int step = 0; step < 60; ++step) {
    for (int t = 0; t < 3; ++t) {
      const int i = row(lp.rng);
      lp.A(i, i % 6) += 1e-3 * lp.normal(lp.rng);
    }
    if (step == 30) lp.A(0, 3) = 0.5;  // row 0 gains a nonzero: three in a row of width two
    lp.ExpectUpdatedMatchesFresh(drifting, step);
  }
  const LinearProgramResult own = lp.Solve(copy);
  ASSERT_EQ(own.status, LpStatus::kOptimal);
  EXPECT_NEAR(own.value, copy_value, 1e-9);
  EXPECT_LE((A_0 * own.x - lp.b).maxCoeff(), 1e-9);
}

TEST(DualSimplexTest, RejectsBadInput) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(DualSimplex(A, Eigen::MatrixXd(0, 3), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()),
               std::invalid_argument);
  EXPECT_THROW(DualSimplex(A, Eigen::MatrixXd(0, 2), Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1)),
               std::invalid_argument);
  Eigen::MatrixXd bad = A;
  bad(1, 0) = std::nan("");
  EXPECT_THROW(DualSimplex(bad, Eigen::MatrixXd(0, 2), Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()),
               std::invalid_argument);
  DualSimplex lp(A, Eigen::MatrixXd(0, 2), Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_THROW((void)lp.Maximise(Eigen::Vector2d(1, 0), Eigen::Vector3d::Ones(), Eigen::VectorXd(0), 1e-9),
               std::invalid_argument);
  EXPECT_THROW((void)lp.Maximise(Eigen::Vector2d(1, kInf), Eigen::Vector2d::Ones(), Eigen::VectorXd(0), 1e-9),
               std::invalid_argument);
}

TEST(DualSimplexTest, WithoutTheBoundsItNeedsItSolvesByTheGeneralSimplex) {
  // y has no lower bound: max x − y over x ≤ 1, y ≥ x − 3 (−x + y ≥ −3) is
  // bounded (x = 1, y = −2); max x − y without that row is unbounded.
  Eigen::MatrixXd A(2, 2);
  A << 1, 0, 1, -1;
  DualSimplex lp(A, Eigen::MatrixXd(0, 2), Eigen::Vector2d(-5, -kInf), Eigen::Vector2d(5, kInf));
  const LinearProgramResult bounded =
      lp.Maximise(Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 3), Eigen::VectorXd(0), 1e-9);
  ASSERT_EQ(bounded.status, LpStatus::kOptimal);
  EXPECT_TRUE(bounded.x.isApprox(Eigen::Vector2d(1, -2), 1e-9));
  EXPECT_FALSE(lp.warm_started());
  DualSimplex free_y(A.topRows(1), Eigen::MatrixXd(0, 2), Eigen::Vector2d(-5, -kInf), Eigen::Vector2d(5, kInf));
  EXPECT_EQ(free_y.Maximise(Eigen::Vector2d(1, -1), Eigen::VectorXd::Ones(1), Eigen::VectorXd(0), 1e-9).status,
            LpStatus::kUnbounded);
  // c_y = 0 and y has no bound at all: still no first basis, but optimal.
  EXPECT_EQ(free_y.Maximise(Eigen::Vector2d(1, 0), Eigen::VectorXd::Ones(1), Eigen::VectorXd(0), 1e-9).status,
            LpStatus::kOptimal);
}

}  // namespace
}  // namespace actpoly
