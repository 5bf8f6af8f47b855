// Property tests over random inputs: round trips, the
// three checks of docs/design.md §5, and exact agreement on integer inputs.
// Run with a fixed seed in CI: RC_PARAMS="seed=…" (scripts/test sets it);
// a failure prints the seed and the shrunk case.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>
#include <string>

#include "actpoly/backends/backend.h"
#include "cases.h"
#include "checks.h"
#include "compare.h"
#include "random_inputs.h"

namespace actpoly {
namespace {

using testing::GaussianPoints;
using testing::MaxPoints;
using testing::MaySkip;
using testing::Registered;

// The backends the floating-point properties hold for. Floating cddlib is
// not among them: on these inputs it silently drops facets (seen: 14 of 15
// on a random 4-D H-rep round trip), which is why it is only a baseline.
const std::vector<std::string> kFloatingBackends = {"dd", "qhull", "cgal"};

RC_GTEST_PROP(ConversionPropertyTest, RandomPointCloudsRoundTrip, ()) {
  const int d = *rc::gen::inRange(2, 8);
  const int n = *rc::gen::inRange(d + 1, MaxPoints(d) + 1);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const VPolytope cloud(GaussianPoints(d, n, seed));
  for (const std::string& name : kFloatingBackends) {
    if (!Registered(name)) continue;
    const std::unique_ptr<ConversionBackend> backend = MakeBackend(name);
    const Conversion h = ToHRepresentation(cloud, *backend);
    if (MaySkip(name, h)) continue;
    RC_ASSERT(h.status == ConversionStatus::kOk);
    RC_ASSERT(h.dimension() == d);
    const ::testing::AssertionResult correct = testing::IsCorrectHRepresentation(cloud, h, 5, 30);
    RC_LOG() << name << ": " << correct.message();
    RC_ASSERT(static_cast<bool>(correct));
    // H → V → the same extreme points.
    const Conversion v = ToVRepresentation(*h.h_rep, *backend);
    RC_LOG() << name << " round trip: " << ToString(v.status) << " " << v.diagnostics.message << "\n";
    if (MaySkip(name, v)) continue;
    RC_ASSERT(v.status == ConversionStatus::kOk);
    RC_ASSERT(testing::SameSupport(*v.v_rep, *h.v_rep, 50, 9, 1e-7));
    // An exact fallback on rounded data may split a degenerate vertex into
    // close ones (docs/design.md §4); otherwise the lists themselves agree.
    if (!v.diagnostics.exact_fallback && !h.diagnostics.exact_fallback) {
      RC_ASSERT(testing::SameColumnSet(v.v_rep->vertices(), h.v_rep->vertices(), 1e-6));
      RC_ASSERT(v.h_rep->num_inequalities() == h.h_rep->num_inequalities());
    }
  }
}

RC_GTEST_PROP(ConversionPropertyTest, RandomHRepresentationsRoundTrip, ()) {
  const int d = *rc::gen::inRange(2, 8);
  const int m = *rc::gen::inRange(d + 1, (d <= 4 ? 20 : 12) + 1);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  // Random unit normals with right-hand side 1: contains a ball around 0,
  // unbounded when the normals do not positively span Rᵈ (handled too).
  const Eigen::MatrixXd normals = GaussianPoints(d, m, seed);
  const HPolytope P(normals.transpose(), Eigen::VectorXd::Ones(m));
  for (const std::string& name : kFloatingBackends) {
    if (!Registered(name)) continue;
    const std::unique_ptr<ConversionBackend> backend = MakeBackend(name);
    const Conversion v = ToVRepresentation(P, *backend);
    if (v.status == ConversionStatus::kUnsupported) {
      // Only for a backend without unbounded support, and only when it is.
      RC_ASSERT(!backend->capabilities().unbounded);
      RC_ASSERT(!P.IsBounded());
      continue;
    }
    if (MaySkip(name, v)) continue;
    RC_ASSERT(v.succeeded());
    const ::testing::AssertionResult correct = testing::IsCorrectVRepresentation(P, v, 6, 30);
    RC_LOG() << name << ": " << correct.message();
    RC_ASSERT(static_cast<bool>(correct));
    if (v.status != ConversionStatus::kOk) continue;  // V → H of unbounded sets is the point-cloud property's job
    // V → H → the same facets.
    const Conversion h = ToHRepresentation(*v.v_rep, *backend);
    if (MaySkip(name, h)) continue;
    RC_LOG() << name << " round trip: " << ToString(h.status) << ", " << h.h_rep->num_inequalities() << " vs "
             << v.h_rep->num_inequalities() << " facets\n";
    RC_ASSERT(h.status == ConversionStatus::kOk);
    // Both supports come from LPs, which on these long, thin sets are good
    // to about 1e-6 relative; the facet lists below are the sharp test.
    RC_ASSERT(testing::SameSupport(*h.h_rep, *v.h_rep, 30, 10, 1e-5));
    if (!v.diagnostics.exact_fallback && !h.diagnostics.exact_fallback) {
      RC_ASSERT(testing::SameFacets(*h.h_rep, *v.h_rep, 1e-6));
    }
  }
}

// dd, dd_exact and cdd_exact on one exact input: each result correct by
// docs/design.md §5, and all of them equal to the last bit.
template <typename Input, typename Convert, typename Check>
void RequireExactAgreement(const Input& input, Convert convert, Check check) {
  std::vector<std::string> names = {"dd", "dd_exact"};
  for (const char* name : {"cdd_exact", "cgal_exact"}) {
    if (Registered(name)) names.push_back(name);
  }
  std::vector<Conversion> results;
  for (const std::string& name : names) {
    const std::unique_ptr<ConversionBackend> backend = MakeBackend(name);
    Conversion result = convert(input, *backend);
    if (result.status == ConversionStatus::kUnsupported) {  // cgal_exact: bounded sets only, and says so
      RC_ASSERT(!backend->capabilities().unbounded);
      continue;
    }
    results.push_back(std::move(result));
    RC_ASSERT(results.back().succeeded());
    const ::testing::AssertionResult correct = check(input, results.back());
    RC_LOG() << name << ": " << correct.message() << "\n";
    RC_ASSERT(static_cast<bool>(correct));
  }
  for (std::size_t i = 1; i < results.size(); ++i) {
    RC_LOG() << names[0] << " vs " << names[i];
    RC_ASSERT(results[i].status == results[0].status);
    RC_ASSERT(results[i].dimension() == results[0].dimension());
    RC_ASSERT(testing::SameColumnSet(results[i].v_rep->vertices(), results[0].v_rep->vertices(), 1e-9));
    RC_ASSERT(testing::SameColumnSet(results[i].v_rep->rays(), results[0].v_rep->rays(), 1e-9));
    RC_ASSERT(testing::SameFacets(*results[i].h_rep, *results[0].h_rep, 1e-9));
  }
}

RC_GTEST_PROP(ConversionPropertyTest, ExactBackendsAgreeOnIntegerInputs, ()) {
  // Small integer points: duplicates, coplanar and collinear subsets and
  // lower-dimensional clouds are common, which is the point.
  const int d = *rc::gen::inRange(2, 6);
  const int n = *rc::gen::inRange(1, (d <= 3 ? 16 : 10) + 1);
  const auto coordinates = *rc::gen::container<std::vector<int>>(d * n, rc::gen::inRange(-3, 4));
  Eigen::MatrixXd V(d, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) V(i, j) = coordinates[j * d + i];
  }
  RC_LOG() << "V =\n" << V << "\n";
  RequireExactAgreement(
      VPolytope(V), [](const VPolytope& P, const ConversionBackend& backend) { return ToHRepresentation(P, backend); },
      [](const VPolytope& P, const Conversion& result) { return testing::IsCorrectHRepresentation(P, result, 7, 20); });
}

RC_GTEST_PROP(ConversionPropertyTest, ExactBackendsAgreeOnIntegerHRepresentations, ()) {
  const int d = *rc::gen::inRange(2, 6);
  const int m = *rc::gen::inRange(d + 1, (d <= 3 ? 14 : 10) + 1);
  const auto entries = *rc::gen::container<std::vector<int>>(m * (d + 1), rc::gen::inRange(-3, 4));
  Eigen::MatrixXd A(m, d);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i) {
    for (int c = 0; c < d; ++c) A(i, c) = entries[i * (d + 1) + c];
    b(i) = std::abs(entries[i * (d + 1) + d]);  // 0 is inside: never empty
    if (A.row(i).isZero()) A(i, i % d) = 1;     // no zero rows
  }
  RC_LOG() << "A =\n" << A << "\nb = " << b.transpose() << "\n";
  RequireExactAgreement(
      HPolytope(A, b),
      [](const HPolytope& P, const ConversionBackend& backend) { return ToVRepresentation(P, backend); },
      [](const HPolytope& P, const Conversion& result) { return testing::IsCorrectVRepresentation(P, result, 8, 20); });
}

}  // namespace
}  // namespace actpoly
