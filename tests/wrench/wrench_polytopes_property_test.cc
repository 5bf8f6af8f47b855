// Property tests for the wrench polytopes (issue 5 item 8): random stances
// of 1–4 contacts with random feet, normals, μ, k, Jacobians and torque
// limits. The structured sum must pass the checks of DESIGN.md §5 against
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

RC_GTEST_PROP(WrenchPolytopesPropertyTest, StructuredFwpIsValidTightCompleteAndMatchesTheGenericHull, ()) {
  const int contacts = *rc::gen::inRange(1, 4);
  static const auto dd = MakeBackend("dd");
  const Stance stance = testing::RandomQuadrupedStance(contacts, *rc::gen::arbitrary<std::uint64_t>(), *dd);
  // qhull is the fallback should the walk meet a tie it cannot settle.
  static const auto qhull = MakeBackend("qhull");
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *qhull, true);
  if (!stance.EmptyContacts().empty()) {
    RC_TAG("a contact's force set is empty");
    RC_ASSERT(fwp.status == ConversionStatus::kEmpty);
    return;
  }
  RC_ASSERT(fwp.status == ConversionStatus::kOk);
  RC_ASSERT(fwp.dimension() == std::min(6, 3 * contacts - (contacts == 2 ? 1 : 0)));
  const VPolytope sums = VertexSums(stance, &ContactSets::feasible);
  // Four support directions: each costs an LP over the H-rep's rows.
  const ::testing::AssertionResult checks = IsCorrectHRepresentation(sums, fwp, 7, 4);
  if (!checks) std::cerr << checks.message() << "\n";
  RC_ASSERT(static_cast<bool>(checks));
  if (fwp.diagnostics.message.find("structured walk failed") != std::string::npos) RC_TAG("structured walk fell back");
  // The generic hull of every vertex sum by qhull, which merges coplanar
  // facets (an exact hull of these rounded sums would split them into
  // slivers, DESIGN.md §4). qhull may give up on a near-degenerate input:
  // that is tagged, not counted as agreement.
  if (sums.num_vertices() > 600) {
    RC_TAG("too many vertex sums for the generic route");
    return;
  }
  const Conversion generic = ComputeFWP(stance, SumMethod::kGeneric, *qhull);
  if (generic.status != ConversionStatus::kOk) {
    RC_TAG("qhull failed");
    return;
  }
  RC_ASSERT(generic.h_rep->num_inequalities() == fwp.h_rep->num_inequalities());
  // Rows [a ; b] agree to 1e-9 relative to the polytope's size (b is in N).
  RC_ASSERT(SameFacets(*generic.h_rep, *fwp.h_rep, 1e-9 * std::max(1.0, fwp.h_rep->b().cwiseAbs().maxCoeff())));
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
