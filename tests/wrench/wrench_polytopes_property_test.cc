// Property tests for the wrench polytopes: random stances
// of 1–4 contacts with random feet, normals, μ, k, Jacobians and torque
// limits. The structured sum must pass the checks of docs/design.md §5 against
// the vertex sums, and agree with the generic hull facet for facet.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <iostream>

#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "checks.h"
#include "compare.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

using testing::IsCorrectHRepresentation;
using testing::SameFacets;
using testing::VertexSums;

/** The structured FWP (with vertices) of a stance whose force sets are all
 * non-empty against its vertex sums: the checks of docs/design.md §5, and the
 * generic hull facet for facet when there are few enough sums. */
void CheckStructuredFwp(const Stance& stance, const Conversion& fwp, const ConversionBackend& qhull) {
  const int contacts = stance.num_contacts();
  RC_ASSERT(fwp.status == ConversionStatus::kOk);
  RC_ASSERT(fwp.dimension() == std::min(6, 3 * contacts - (contacts == 2 ? 1 : 0)));
  if (fwp.diagnostics.message.find("structured walk failed") != std::string::npos) RC_TAG("structured walk fell back");
  const VPolytope sums = VertexSums(stance, &ContactSets::feasible);
  // Four support directions: each costs an LP over the H-rep's rows.
  const ::testing::AssertionResult checks = IsCorrectHRepresentation(sums, fwp, 7, 4);
  if (!checks) std::cerr << checks.message() << "\n";
  RC_ASSERT(static_cast<bool>(checks));
  // The generic hull of every vertex sum by qhull, which merges coplanar
  // facets (an exact hull of these rounded sums would split them into
  // slivers, docs/design.md §4). qhull may give up on a near-degenerate input:
  // that is tagged, not counted as agreement.
  if (sums.num_vertices() > 600) {
    RC_TAG("too many vertex sums for the generic route");
    return;
  }
  const Conversion generic = ComputeFWP(stance, SumMethod::kGeneric, qhull);
  if (generic.status != ConversionStatus::kOk) {
    RC_TAG("qhull failed");
    return;
  }
  RC_ASSERT(generic.h_rep->num_inequalities() == fwp.h_rep->num_inequalities());
  // Rows [a ; b] agree to 1e-9 relative to the polytope's size (b is in N).
  RC_ASSERT(SameFacets(*generic.h_rep, *fwp.h_rep, 1e-9 * std::max(1.0, fwp.h_rep->b().cwiseAbs().maxCoeff())));
}

RC_GTEST_PROP(WrenchPolytopesPropertyTest, StructuredFwpIsValidTightCompleteAndMatchesTheGenericHull, ()) {
  const int contacts = *rc::gen::inRange(1, 4);
  static const auto dd = MakeBackend("dd");
  const Stance stance = testing::RandomQuadrupedStance(contacts, *rc::gen::arbitrary<std::uint64_t>(), *dd);
  // Strict: a walk that fails fails the test (no fallback to qhull's hull,
  // which would compare qhull with qhull).
  static const auto qhull = MakeBackend("qhull");
  if (!stance.EmptyContacts().empty()) {
    RC_TAG("a contact's force set is empty");
    RC_ASSERT(ComputeFWP(stance, SumMethod::kStructuredStrict, *qhull).status == ConversionStatus::kEmpty);
    return;
  }
  CheckStructuredFwp(stance, ComputeFWP(stance, SumMethod::kStructuredStrict, *qhull, true), *qhull);
}

// Mirror-symmetric legs (a pair, or a pair and a third leg; four legs are
// the symmetric HyQ test's): many facets have summand faces with shared
// directions, which the walk splits into classes or walks whole. A fixed
// sample of 300 stances.
TEST(WrenchPolytopesPropertyTest, StructuredFwpOfMirroredLegsIsValidTightCompleteAndMatchesTheGenericHull) {
  const auto dd = MakeBackend("dd");
  const auto qhull = MakeBackend("qhull");
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Stance stance = testing::MirroredQuadrupedStance(2 + static_cast<int>(seed % 2), seed, *dd);
    if (!stance.EmptyContacts().empty()) continue;
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructuredStrict, *qhull, true);
    // CheckStructuredFwp asserts with RC_ASSERT, which throws on failure.
    EXPECT_NO_THROW(CheckStructuredFwp(stance, fwp, *qhull)) << "seed " << seed << ": " << fwp.diagnostics.message;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

// Stances the walk once got wrong, now walked without the generic hull. In
// the first four a rotation about a degenerate facet's ridge left the
// ridge — its normal, from an ill-conditioned dual basis, leant on the
// ridge's own directions — and the walk gave up (qhull's hull of the
// vertex sums fails on three of them too). Two have a facet with a
// near-coplanar neighbour ~7e-9 (relative) away, on which the checks once
// counted generators off the facet.
TEST(WrenchPolytopesPropertyTest, StancesTheWalkOnceGotWrongAreWalked) {
  const auto dd = MakeBackend("dd");
  const auto qhull = MakeBackend("qhull");
  const std::pair<const char*, Stance> stances[] = {
      {"mirrored 3/6", testing::MirroredQuadrupedStance(3, 6, *dd)},
      {"mirrored 3/450080155122342950", testing::MirroredQuadrupedStance(3, 450080155122342950ULL, *dd)},
      {"mirrored 4/39", testing::MirroredQuadrupedStance(4, 39, *dd)},
      {"random 3/32153990644479", testing::RandomQuadrupedStance(3, 32153990644479ULL, *dd)},
      {"mirrored 3/1953349243546748", testing::MirroredQuadrupedStance(3, 1953349243546748ULL, *dd)}};
  for (const auto& [name, stance] : stances) {
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructuredStrict, *qhull, true);
    ASSERT_EQ(fwp.status, ConversionStatus::kOk) << name << ": " << fwp.diagnostics.message;
    EXPECT_NO_THROW(CheckStructuredFwp(stance, fwp, *qhull)) << name;
  }
}

RC_GTEST_PROP(WrenchPolytopesPropertyTest, ZonotopeAwpMatchesTheStructuredSum, ()) {
  const int contacts = *rc::gen::inRange(1, 5);
  static const auto dd = MakeBackend("dd");
  const Stance stance = testing::RandomQuadrupedStance(contacts, *rc::gen::arbitrary<std::uint64_t>(), *dd);
  const Conversion zonotope = ComputeAWP(stance, SumMethod::kZonotope, *dd);
  const Conversion structured = ComputeAWP(stance, SumMethod::kStructured, *dd);
  RC_ASSERT(zonotope.status == ConversionStatus::kOk);
  RC_ASSERT(structured.status == ConversionStatus::kOk);
  RC_ASSERT(zonotope.h_rep->num_equalities() == structured.h_rep->num_equalities());
  RC_ASSERT(SameFacets(*zonotope.h_rep, *structured.h_rep, 1e-6));
}

}  // namespace
}  // namespace actpoly
