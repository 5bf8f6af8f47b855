// The exact walk against the facet enumeration: the same facets (keys and
// normals) on generic stances and on the near-symmetric ones the floating
// walk cannot settle, with far fewer choices decided, and on the symmetric
// stance, whose facets are not all products; and the same facets whether
// floating point and double-double or the integers decide the choices,
// and whether the walk's tables are fresh or kept from another sum.

#include "minkowski/exact_walk.h"

#include <gtest/gtest.h>

#include "actpoly/wrench/internal/minkowski_sum.h"
#include "actpoly/wrench/internal/stance_summands.h"
#include "actpoly/wrench/sum_workspace.h"
#include "checks.h"
#include "same_facets.h"
#include "wrench_cases.h"

namespace actpoly::internal::minkowski {
namespace {

std::vector<Summand> FwpSummands(const Stance& stance) { return StanceSummands(stance, &ContactSets::feasible); }

/** The walk finds the enumeration's facets, deciding far fewer choices. */
void ExpectTheEnumeratedFacets(const std::vector<Summand>& summands) {
  FacetEnumeration walked(summands), enumerated(summands);
  ExactWalk walk(walked);
  ASSERT_TRUE(walk.Run()) << walk.message();
  ASSERT_TRUE(enumerated.Run()) << enumerated.message();
  EXPECT_LT(walked.leaves() * 4, enumerated.leaves());
  ExpectSameFacets(walked.facets(), enumerated.facets());
}

TEST(ExactWalkTest, FindsTheEnumeratedFacetsOnGenericStances) {
  const auto dd = MakeBackend("dd");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    ExpectTheEnumeratedFacets(FwpSummands(testing::RandomQuadrupedStance(4, seed, *dd)));
  }
}

TEST(ExactWalkTest, FindsTheEnumeratedFacetsOnNearSymmetricStances) {
  const auto dd = MakeBackend("dd");
  for (const testing::NearSymmetry& near :
       {testing::NearSymmetry{.foot_shift = 1e-9}, testing::NearSymmetry{.foot_shift = 1e-5},
        testing::NearSymmetry{.joint_decimals = 3}, testing::NearSymmetry{.mu_spread = 1e-7}}) {
    const std::vector<Summand> summands = FwpSummands(testing::NearSymmetricHyQStance(near, 7, *dd));
    ASSERT_EQ(StructuredMinkowskiSum(summands, false).status, ConversionStatus::kNumericalFailure);
    ExpectTheEnumeratedFacets(summands);
  }
}

// Error bounds a trillion times wider send almost every decision to the
// integers: the same facets. Legs' cones a hair apart (μ spread by 1e-7)
// make rows nearly dependent in pairs, whose least singular value is far
// below any one row's residual against the rows before it.
TEST(ExactWalkTest, FilteredDecisionsAreTheExactOnes) {
  const auto dd = MakeBackend("dd");
  for (const testing::NearSymmetry& near :
       {testing::NearSymmetry{.mu_spread = 1e-7}, testing::NearSymmetry{.foot_shift = 1e-9}}) {
    const std::vector<Summand> summands = FwpSummands(testing::NearSymmetricHyQStance(near, 7, *dd));
    FacetEnumeration filtered(summands), exact(summands, {.max_exact_leaves = 1'000'000, .filter_margin = 1e12});
    ExactWalk filtered_walk(filtered), exact_walk(exact);
    ASSERT_TRUE(filtered_walk.Run()) << filtered_walk.message();
    ASSERT_TRUE(exact_walk.Run()) << exact_walk.message();
    EXPECT_GT(exact.exact_leaves(), filtered.exact_leaves());
    ExpectSameFacets(filtered.facets(), exact.facets());
  }
}

// The symmetric stance (its legs' force polytopes from floating IK, so equal
// only to rounding): facets that are not products, whose ridges come from
// the enumeration within them, and the enumeration's facets.
TEST(ExactWalkTest, WalksTheSymmetricStance) {
  const auto dd = MakeBackend("dd");
  const std::vector<Summand> summands = FwpSummands(testing::HyQSymmetricStance(*dd));
  FacetEnumeration facets(summands);
  ExactWalk walk(facets);
  ASSERT_TRUE(walk.Run()) << walk.message();
  int products = 0;
  for (const EnumeratedFacet& f : facets.facets()) products += f.product;
  EXPECT_LT(products, static_cast<int>(facets.facets().size()));
  ExpectTheEnumeratedFacets(summands);
}

// A workspace kept from sum to sum (a controller's) gives each sum the
// facets (and vertices) a fresh walk gives it, to the bit, whatever came
// before.
TEST(ExactWalkTest, AKeptWorkspaceGivesWhatAFreshWalkGives) {
  const auto dd = MakeBackend("dd");
  SumWorkspace workspace;
  for (const testing::NearSymmetry& near :
       {testing::NearSymmetry{.foot_shift = 1e-9}, testing::NearSymmetry{.mu_spread = 1e-7},
        testing::NearSymmetry{.foot_shift = 1e-9}, testing::NearSymmetry{.joint_decimals = 3}}) {
    const std::vector<Summand> summands = FwpSummands(testing::NearSymmetricHyQStance(near, 7, *dd));
    const Conversion fresh = ExactMinkowskiSum(summands, true);
    const Conversion kept = ExactMinkowskiSum(summands, true, &workspace);
    ASSERT_EQ(fresh.status, ConversionStatus::kOk) << fresh.diagnostics.message;
    ASSERT_EQ(kept.status, ConversionStatus::kOk) << kept.diagnostics.message;
    EXPECT_EQ(kept.h_rep->A(), fresh.h_rep->A());
    EXPECT_EQ(kept.h_rep->b(), fresh.h_rep->b());
    EXPECT_EQ(kept.v_rep->vertices(), fresh.v_rep->vertices());
    EXPECT_EQ(kept.diagnostics.message, fresh.diagnostics.message);
  }
}

}  // namespace
}  // namespace actpoly::internal::minkowski
