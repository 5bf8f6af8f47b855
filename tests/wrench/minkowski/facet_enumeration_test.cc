// The facet enumeration against the walk on generic stances (the same
// facets and vertices), and on near-symmetric stances that the walk cannot
// settle: valid and complete against the vertex sums, the same facets
// whether floating decisions or rational arithmetic settle the close calls,
// and vertices on their facets giving the vertex sums' support function.

#include "minkowski/facet_enumeration.h"

#include <gtest/gtest.h>

#include <random>

#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/internal/stance_summands.h"
#include "checks.h"
#include "same_facets.h"
#include "wrench_cases.h"

namespace actpoly::internal::minkowski {
namespace {

std::vector<Summand> FwpSummands(const Stance& stance) { return StanceSummands(stance, &ContactSets::feasible); }

HPolytope Rows(const FacetEnumeration& e) {
  Eigen::MatrixXd A(e.facets().size(), 6);
  Eigen::VectorXd b(e.facets().size());
  for (size_t f = 0; f < e.facets().size(); ++f) {
    A.row(static_cast<Eigen::Index>(f)) = e.facets()[f].normal.transpose();
    b[static_cast<Eigen::Index>(f)] = e.facets()[f].value;
  }
  return HPolytope(A, b);
}

/** Each facet's vertices lie on it. */
void ExpectVerticesOnTheirFacets(const Conversion& sum) {
  const double scale = DataScale(sum.v_rep->vertices());
  for (int f = 0; f < sum.incidence.num_facets(); ++f) {
    for (int v : sum.incidence.facet_vertices[f]) {
      EXPECT_NEAR(sum.h_rep->A().row(f).dot(sum.v_rep->vertices().col(v)), sum.h_rep->b()[f], 1e-9 * scale);
    }
  }
}

TEST(FacetEnumerationTest, FindsTheWalksFacetsOnGenericStances) {
  const auto dd = MakeBackend("dd");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    const Stance stance = testing::RandomQuadrupedStance(4, seed, *dd);
    const std::vector<Summand> summands = FwpSummands(stance);
    const Conversion walk = StructuredMinkowskiSum(summands, false);
    ASSERT_EQ(walk.status, ConversionStatus::kOk);
    FacetEnumeration e(summands);
    ASSERT_TRUE(e.Run()) << e.message();
    EXPECT_TRUE(testing::IsValidAndSupported(Rows(e), testing::VertexSums(stance, &ContactSets::feasible), 5, 20));
    // The same facets: as many, each a walk facet's normal and value.
    ASSERT_EQ(static_cast<int>(e.facets().size()), walk.h_rep->num_inequalities());
    for (const EnumeratedFacet& f : e.facets()) {
      const double near = ((walk.h_rep->A().rowwise() - f.normal.transpose()).rowwise().norm()).minCoeff();
      EXPECT_LT(near, 1e-9);
    }
  }
}

TEST(FacetEnumerationTest, RationalArithmeticAgreesWithTheFilteredDecisions) {
  const auto dd = MakeBackend("dd");
  testing::NearSymmetry near;
  near.foot_shift = 1e-9;
  const Stance stance = testing::NearSymmetricHyQStance(near, 7, *dd);
  const std::vector<Summand> summands = FwpSummands(stance);
  ASSERT_EQ(StructuredMinkowskiSum(summands, false).status, ConversionStatus::kNumericalFailure);
  FacetEnumeration filtered(summands);
  ASSERT_TRUE(filtered.Run()) << filtered.message();
  EXPECT_GT(filtered.exact_leaves(), 0);
  EXPECT_TRUE(testing::IsValidAndSupported(Rows(filtered), testing::VertexSums(stance, &ContactSets::feasible), 5, 20));
  // Error bounds 1000 times wider send many more choices past floating
  // point, and more to rationals: the facets must be the same ones.
  FacetEnumeration wider(summands, {.max_exact_leaves = 1'000'000, .filter_margin = 1e3});
  ASSERT_TRUE(wider.Run()) << wider.message();
  EXPECT_GT(wider.refined_leaves(), 2 * filtered.refined_leaves());
  EXPECT_GT(wider.exact_leaves(), filtered.exact_leaves());
  ExpectSameFacets(wider.facets(), filtered.facets());
}

// The exact route's vertices are the floating walk's on a random stance,
// where the members of the cones' degenerate facets are vertices or not by
// exact ranks of their facets' normals; and they lie on their facets.
TEST(FacetEnumerationTest, VerticesAreTheVertexSumsOnTheFacets) {
  const auto dd = MakeBackend("dd");
  const Stance stance = testing::RandomQuadrupedStance(4, 4, *dd);
  const std::vector<Summand> summands = FwpSummands(stance);
  const Conversion walk = StructuredMinkowskiSum(summands, true);
  ASSERT_EQ(walk.status, ConversionStatus::kOk);
  const Conversion enumerated = ExactMinkowskiSum(summands, true);
  ASSERT_EQ(enumerated.status, ConversionStatus::kOk) << enumerated.diagnostics.message;
  ASSERT_EQ(enumerated.v_rep->num_vertices(), walk.v_rep->num_vertices());
  for (Eigen::Index v = 0; v < enumerated.v_rep->num_vertices(); ++v) {
    const double near =
        (walk.v_rep->vertices().colwise() - enumerated.v_rep->vertices().col(v)).colwise().norm().minCoeff();
    EXPECT_LT(near, 1e-9 * DataScale(walk.v_rep->vertices()));
  }
  ExpectVerticesOnTheirFacets(enumerated);
}

// Near-symmetric stances, whose facet normals through a member can be
// nearly dependent (the floating ranks cannot tell): the vertices lie on
// their facets and give the vertex sums' support function.
TEST(FacetEnumerationTest, VerticesOfNearSymmetricStancesAreComplete) {
  const auto dd = MakeBackend("dd");
  for (const testing::NearSymmetry& near :
       {testing::NearSymmetry{.foot_shift = 1e-9}, testing::NearSymmetry{.mu_spread = 1e-7}}) {
    const Stance stance = testing::NearSymmetricHyQStance(near, 7, *dd);
    const Conversion exact = ExactMinkowskiSum(FwpSummands(stance), true);
    ASSERT_EQ(exact.status, ConversionStatus::kOk) << exact.diagnostics.message;
    ExpectVerticesOnTheirFacets(exact);
    const Eigen::MatrixXd sums = testing::VertexSums(stance, &ContactSets::feasible).vertices();
    const double scale = DataScale(sums);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd u = Eigen::VectorXd::NullaryExpr(6, [&] { return normal(rng); });
      EXPECT_NEAR((u.transpose() * exact.v_rep->vertices()).maxCoeff(), (u.transpose() * sums).maxCoeff(),
                  1e-9 * scale * u.norm());
    }
  }
}

}  // namespace
}  // namespace actpoly::internal::minkowski
