#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/backends/internal/factories.h"
#include "cases.h"
#include "checks.h"
#include "compare.h"

namespace actpoly {
namespace {

TEST(DdBackendTest, ExactFallbackRepairsAFailedFloatingRun) {
  // A zero tolerance of 0.3 makes the floating run misclassify signs; the
  // verification must catch it and the exact run must give the true result.
  const std::unique_ptr<ConversionBackend> sloppy = internal::MakeDdBackend({.zero_tolerance = 0.3});
  const HPolytope leg = testing::MakeLegCone(4);
  const Conversion result = ToVRepresentation(leg, *sloppy);
  ASSERT_TRUE(result.succeeded()) << result.diagnostics.message;
  EXPECT_TRUE(result.diagnostics.exact_fallback);
  EXPECT_NE(result.diagnostics.message.find("exact"), std::string::npos) << result.diagnostics.message;
  EXPECT_TRUE(testing::SameColumnSet(result.v_rep->vertices(), testing::BruteForceVertices3(leg, 1e-7), 1e-7));
  EXPECT_TRUE(testing::IsCorrectVRepresentation(leg, result, 1));
}

// A conversion whose work passes the budget stops with a status and a
// message that says so, in both arithmetics, instead of running on.
TEST(DdBackendTest, WorkBudgetStopsALargeConversionWithAClearStatus) {
  const HPolytope leg = testing::MakeLegCone(16);
  ASSERT_TRUE(ToVRepresentation(leg, *MakeBackend("dd")).succeeded());
  for (const bool exact : {false, true}) {
    const std::unique_ptr<ConversionBackend> tight = internal::MakeDdBackend({.exact_only = exact, .work_budget = 50});
    const Conversion result = ToVRepresentation(leg, *tight);
    EXPECT_EQ(result.status, ConversionStatus::kNumericalFailure);
    EXPECT_NE(result.diagnostics.message.find("over the work budget"), std::string::npos) << result.diagnostics.message;
  }
}

TEST(DdBackendTest, FloatingRunNeedsNoFallbackOnTheLegCone) {
  const Conversion result = ToVRepresentation(testing::MakeLegCone(8), *MakeBackend("dd"));
  ASSERT_TRUE(result.succeeded());
  EXPECT_FALSE(result.diagnostics.exact_fallback);
  EXPECT_TRUE(result.diagnostics.verified);
}

TEST(DdBackendTest, ExactRunRecoversIntegerRowsAfterNormalisation) {
  // x ≥ 0, y ≥ 0, x + 3y ≤ 3: the row (1, 3)/√10 is irrational after
  // normalisation, yet the exact run must land on (3, 0) and (0, 1) exactly.
  Eigen::MatrixXd A(3, 2);
  A << -1, 0, 0, -1, 1, 3;
  const HPolytope triangle(A, Eigen::Vector3d(0, 0, 3));
  for (const char* name : {"dd_exact", "cdd_exact"}) {
    const std::vector<std::string> known = KnownBackends();
    if (std::find(known.begin(), known.end(), name) == known.end()) continue;
    const Conversion result = ToVRepresentation(triangle, *MakeBackend(name));
    ASSERT_TRUE(result.succeeded()) << name;
    Eigen::MatrixXd expected(2, 3);
    expected << 0, 3, 0, 0, 0, 1;
    EXPECT_TRUE(testing::SameColumnSet(result.v_rep->vertices(), expected, 0.0)) << name << "\n"
                                                                                 << result.v_rep->vertices();
  }
}

TEST(DdBackendTest, LinesComeBackAsRayPairs) {
  // { |y| ≤ 1 } in R²: the line direction ±e_x and the two boundary lines.
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, 0, -1;
  const HPolytope strip(A, Eigen::Vector2d(1, 1));
  const Conversion result = ToVRepresentation(strip, *MakeBackend("dd"));
  ASSERT_EQ(result.status, ConversionStatus::kUnbounded);
  EXPECT_EQ(result.v_rep->num_vertices(), 2);
  ASSERT_EQ(result.v_rep->num_rays(), 2);
  EXPECT_NEAR(std::abs(result.v_rep->rays()(0, 0)), 1.0, 1e-12);
  EXPECT_NEAR((result.v_rep->rays().col(0) + result.v_rep->rays().col(1)).norm(), 0.0, 1e-12);
  EXPECT_EQ(result.h_rep->num_inequalities(), 2);
  EXPECT_TRUE(testing::IsCorrectVRepresentation(strip, result, 2));
}

TEST(DdBackendTest, TrivialSetsHaveDefinedResults) {
  const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");
  const Conversion empty = ToHRepresentation(VPolytope::MakeEmpty(4), *dd);
  EXPECT_EQ(empty.status, ConversionStatus::kEmpty);
  EXPECT_EQ(empty.dimension(), -1);
  const Conversion point = ToHRepresentation(VPolytope(Eigen::Vector3d(1, 2, 3)), *dd);
  ASSERT_EQ(point.status, ConversionStatus::kOk);
  EXPECT_EQ(point.dimension(), 0);
  EXPECT_EQ(point.h_rep->num_equalities(), 3);
  EXPECT_TRUE(point.h_rep->Contains(Eigen::Vector3d(1, 2, 3), 1e-12));
  const Conversion everything = ToVRepresentation(HPolytope(Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)), *dd);
  ASSERT_EQ(everything.status, ConversionStatus::kUnbounded);
  EXPECT_EQ(everything.v_rep->num_rays(), 4);  // ±e₁, ±e₂
  EXPECT_EQ(everything.h_rep->num_inequalities(), 0);
}

// With more than 64 rays the adjacency test intersects the rows' ray sets
// instead of scanning the rays: both directions of a 6-D case with about a
// thousand facets must agree with qhull and round-trip.
TEST(DdBackendTest, ManyRaysAgreeWithQhullBothWays) {
  const VPolytope cloud(testing::SpherePoints(6, 28, 5));
  const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");
  const std::unique_ptr<ConversionBackend> qhull = MakeBackend("qhull");
  const Conversion h = ToHRepresentation(cloud, *dd);
  const Conversion reference = ToHRepresentation(cloud, *qhull);
  ASSERT_EQ(h.status, ConversionStatus::kOk) << h.diagnostics.message;
  ASSERT_GT(h.h_rep->num_inequalities(), 300);
  EXPECT_EQ(h.v_rep->num_vertices(), 28);
  EXPECT_TRUE(testing::SameFacets(*h.h_rep, *reference.h_rep, 1e-9));
  const Conversion back = ToVRepresentation(*h.h_rep, *dd);
  ASSERT_EQ(back.status, ConversionStatus::kOk) << back.diagnostics.message;
  EXPECT_TRUE(testing::SameColumnSet(back.v_rep->vertices(), cloud.vertices(), 1e-9));
}

TEST(DdBackendTest, IsSafeToCallFromTwoThreadsAtOnce) {
  const HPolytope leg = testing::MakeLegCone(8);
  const VPolytope cloud(testing::SpherePoints(4, 24, 3));
  for (const std::string& name : KnownBackends()) {
    const std::unique_ptr<ConversionBackend> backend = MakeBackend(name);
    const Conversion leg_reference = ToVRepresentation(leg, *backend);
    const Conversion cloud_reference = ToHRepresentation(cloud, *backend);
    std::vector<int> mismatches(2, 0);
    auto work = [&](int id) {
      for (int i = 0; i < 30; ++i) {
        const Conversion v = ToVRepresentation(leg, *backend);
        const Conversion h = ToHRepresentation(cloud, *backend);
        const bool same = testing::SameColumnSet(v.v_rep->vertices(), leg_reference.v_rep->vertices(), 1e-9) &&
                          testing::SameFacets(*h.h_rep, *cloud_reference.h_rep, 1e-9);
        mismatches[id] += same ? 0 : 1;
      }
    };
    std::thread first(work, 0);
    std::thread second(work, 1);
    first.join();
    second.join();
    EXPECT_EQ(mismatches[0] + mismatches[1], 0) << name;
  }
}

}  // namespace
}  // namespace actpoly

namespace actpoly {
namespace {

// The generic route to a 3-leg actuation wrench polytope (512 vertex sums in
// R⁶) must find exactly the zonotope's facets: floating cddlib returns 172 of
// the 222 here with status ok, which is what this guards dd and qhull against.
TEST(ConversionBackendTest, ThreeLegWrenchSumsGiveExactlyTheZonotopeFacets) {
  Eigen::MatrixXd generators;
  const VPolytope sums(testing::WrenchSums(3, 7, &generators));
  const Eigen::MatrixXd normals = testing::ZonotopeFacetNormals(generators);
  ASSERT_EQ(normals.cols(), 222);
  for (const char* name : {"dd", "qhull"}) {
    const std::vector<std::string> known = KnownBackends();
    if (std::find(known.begin(), known.end(), name) == known.end()) continue;
    const Conversion result = ToHRepresentation(sums, *MakeBackend(name));
    ASSERT_EQ(result.status, ConversionStatus::kOk) << name;
    EXPECT_EQ(result.h_rep->num_inequalities(), normals.cols()) << name;
    for (int i = 0; i < result.h_rep->num_inequalities(); ++i) {
      EXPECT_GT((normals.transpose() * result.h_rep->A().row(i).transpose()).maxCoeff(), 1.0 - 1e-9) << name;
    }
    EXPECT_TRUE(testing::IsCorrectHRepresentation(sums, result, 3, 20)) << name;
  }
}

}  // namespace
}  // namespace actpoly
